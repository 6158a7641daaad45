#pragma once
// The provenance of a run, written into every certificate beside the build (software_json): what a
// rerun needs that the build does not say.
//   command_line     : the program's arguments as given (set once by main; null in the tests, which
//                      call the library directly), each quoted for a POSIX shell where needed;
//   utc              : the time the certificate was written, ISO 8601 in UTC;
//   host, cpu        : gethostname(), the "model name" of /proc/cpuinfo (null where unknown);
//   hardware_threads : std::thread::hardware_concurrency() (the threads used are in the command line).
#include <string>
#include <vector>

#include "json/json.hpp"

namespace diskcert {

// The paper whose claims diskcert certifies, by its title (as printed; no author is printed with it).
inline constexpr const char* paper_title =
    "An investigation of the stability of the periodic motion of a rigid body when there are collisions with a horizontal plane";

void set_command_line(const std::vector<std::string>& argv);
json::value run_json();
// One line for Markdown and text reports: "command `...`, 2026-12-16T10:00:00Z, host h (cpu), n hardware threads".
std::string run_text();
// "## Provenance" with the build (software) and the run, for the end of a Markdown certificate.
std::string provenance_markdown();
// The short form for a figure's subtitle: "2026-12-16T10:00:00Z, <cpu>, n hardware threads".
std::string run_brief();

}  // namespace diskcert
