#pragma once
// Fixture for the include-rule test: core may not include impulsive.
#include "cavoid/impulsive/box_exit.hpp"
