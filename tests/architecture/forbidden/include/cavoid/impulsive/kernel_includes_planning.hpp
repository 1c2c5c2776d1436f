#pragma once
// Fixture for the include-rule test: impulsive/ (the memo's kernels) may not include avoidance/.
#include "cavoid/avoidance/sweep.hpp"
