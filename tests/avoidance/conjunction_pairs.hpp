#pragma once
// Two conjunctions of one manoeuvring object (object 1) for the several-conjunction tests.
#include <cstdio>
#include <vector>

#include "cavoid/conjunction/conjunction.hpp"
#include "conjunction/synthetic_conjunction.hpp"

namespace cavoid::test {

/// Two conjunctions of object 1 (designator 12345, HBR 10 m) whose TCAs are offset_s apart, as
/// CDMs give them (aggregate_pc.test.cpp, several_execution_error.test.cpp).
inline std::vector<Conjunction> offset_pair(double offset_s) {
  Conjunction a = test::synthetic_conjunction({20, 0, 15}, {50, 400, 20}, {80, 900, 40}, 60);
  Conjunction b = test::synthetic_conjunction({-25, 0, 10}, {40, 350, 25}, {60, 700, 35}, 120);
  for (Conjunction* c : {&a, &b}) c->object1.designator = "12345";
  a.tca_utc = "2026-01-01T00:00:00.000";
  const int s = static_cast<int>(offset_s);
  char buf[64];
  std::snprintf(buf, sizeof buf, "2026-01-01T%02d:%02d:%02d.000", s / 3600, (s / 60) % 60, s % 60);
  b.tca_utc = buf;
  a.source = "a";
  b.source = "b";
  return {a, b};
}

/// Two conjunctions of one primary (designator 99001), TCAs 3 h apart, HBR 10 m
/// (several_verification.test.cpp, several_execution_error_verification.test.cpp).
inline std::vector<Conjunction> three_hour_pair() {
  Conjunction a = test::synthetic_conjunction(Vector3d(30, 0, 40), Vector3d(40, 300, 20), Vector3d(40, 250, 20), 60.0);
  Conjunction b =
      test::synthetic_conjunction(Vector3d(-20, 0, 60), Vector3d(30, 200, 25), Vector3d(30, 200, 25), 120.0);
  a.tca_utc = "2020-12-16T12:00:00.000";
  b.tca_utc = "2020-12-16T15:00:00.000";
  for (Conjunction* c : {&a, &b}) c->object1.designator = "99001";
  a.source = "a", b.source = "b";
  return {a, b};
}

}  // namespace cavoid::test
