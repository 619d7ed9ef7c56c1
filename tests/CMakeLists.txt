file(GLOB CASCADE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(unit_tests ${CASCADE_TEST_SOURCES})
target_compile_options(unit_tests PRIVATE ${CASCADE_WARNINGS})
target_link_libraries(unit_tests PRIVATE cascade_core Boost::unit_test_framework)
target_compile_definitions(unit_tests PRIVATE BOOST_TEST_DYN_LINK)

# One CTest entry per Boost.Test suite, so a failure names its suite.
foreach(suite contact_law forces neighbours ledger cases)
  add_test(NAME unit.${suite} COMMAND unit_tests --run_test=${suite} --log_level=test_suite)
  set_tests_properties(unit.${suite} PROPERTIES LABELS unit)
endforeach()

add_test(NAME cli.bad_input COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_bad_input.sh $<TARGET_FILE:cascade>)
set_tests_properties(cli.bad_input PROPERTIES LABELS cli)

# The verification suite: every check of `cascade verify` (about 5 s).
add_test(NAME verify.all COMMAND cascade verify --report ${CMAKE_CURRENT_BINARY_DIR}/verify_report.json)
set_tests_properties(verify.all PROPERTIES LABELS verify)
