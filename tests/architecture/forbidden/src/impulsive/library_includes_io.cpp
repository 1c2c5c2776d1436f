// Fixture for the include-rule test: no library area but io may include io.
#include "cavoid/io/csv_writer.hpp"
