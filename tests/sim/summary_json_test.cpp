// summary.json writer: nesting from dotted keys, sorted keys, exact numbers, escaping.
#include <gtest/gtest.h>

#include <cmath>

#include "ccsim/sim/summary_json.hpp"

TEST(Json, NestsDottedKeysAndSortsThem) {
  ccsim::sim::JsonObject j;
  j.set("timing.wall_s", 1.5);
  j.set("contact.peak_force_N", 2.0);
  j.set("contact.losses", 3L);
  j.set("name", std::string("a\"b"));
  j.set("ok", true);
  EXPECT_EQ(j.dump(),
            "{\n"
            "  \"contact\": {\n"
            "    \"losses\": 3,\n"
            "    \"peak_force_N\": 2\n"
            "  },\n"
            "  \"name\": \"a\\\"b\",\n"
            "  \"ok\": true,\n"
            "  \"timing\": {\n"
            "    \"wall_s\": 1.5\n"
            "  }\n"
            "}\n");
}

TEST(Json, NumbersRoundTripAndNonFiniteIsNull) {
  ccsim::sim::JsonObject j;
  j.set("x", 0.1);
  j.set("y", std::nan(""));
  const std::string s = j.dump();
  EXPECT_NE(s.find("\"x\": 0.10000000000000001"), std::string::npos) << s;
  EXPECT_NE(s.find("\"y\": null"), std::string::npos) << s;
}
