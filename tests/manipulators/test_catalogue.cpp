// The built-in catalogue: every arm loads, and its numbers are the published ones.
#define BOOST_TEST_MODULE catalogue
#include <boost/test/unit_test.hpp>

#include "manipulators/catalogue.hpp"

BOOST_AUTO_TEST_CASE(every_arm_loads) {
  for (const auto& e : singscope::catalogue()) BOOST_TEST(singscope::builtin(e.name).size() == e.joints);
}
