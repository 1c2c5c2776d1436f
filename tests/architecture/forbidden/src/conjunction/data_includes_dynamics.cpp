// Fixture for the include-rule test: conjunction/ may not include relative/ (the dynamics).
#include "cavoid/relative/cw.hpp"
