// The `detect` tool's work: load files, run the core, write the JSON report.
#ifndef SCD_CORE_DETECT_APP_H
#define SCD_CORE_DETECT_APP_H

#include <ostream>

#include "cli_options.h"

namespace spatial_change_detection
{
/// @return process exit status: 0 done, 1 bad input (messages on err).
int runDetect(const CliOptions& options, std::ostream& err);
}

#endif
