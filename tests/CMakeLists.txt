add_executable(unit_tests test_main.cpp)
target_compile_options(unit_tests PRIVATE ${CASCADE_WARNINGS})
target_link_libraries(unit_tests PRIVATE cascade_core Boost::unit_test_framework)
