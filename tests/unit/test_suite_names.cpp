// The suite's contract with ctest: catch_discover_tests hands the test names to CMake as a list,
// and an unbalanced '[' in a name makes CMake join the names after it into one ctest entry (those
// tests then hide behind one line, and the count drops).
#include <catch2/catch.hpp>
#include <string>

TEST_CASE("no test name has an unbalanced square bracket", "[suite]") {
  const auto& tests = Catch::getRegistryHub().getTestCaseRegistry().getAllTests();
  CHECK(tests.size() > 200);
  for (const Catch::TestCase& t : tests) {
    int depth = 0;
    for (const char ch : t.name) {
      depth += ch == '[' ? 1 : ch == ']' ? -1 : 0;
      if (depth < 0) break;
    }
    INFO(t.name);
    CHECK(depth == 0);
  }
}
