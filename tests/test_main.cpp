#define BOOST_TEST_MODULE cascade
#include <boost/test/unit_test.hpp>
