#define BOOST_TEST_MODULE cascade
#include <boost/test/included/unit_test.hpp>
