#include <gtest/gtest.h>

#include "igmpc/mission/geolocation_mission.h"

TEST(Smoke, Builds) { SUCCEED(); }
