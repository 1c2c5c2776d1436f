// Fixture for the include-rule test: conjunction/ (data and probability) may not include the
// planning area above it.
#include "cavoid/avoidance/exact_avoidance.hpp"
