#include "records/provenance.hpp"

#include <mpfr.h>
#include <unistd.h>

#include <ctime>
#include <fstream>
#include <mutex>
#include <optional>
#include <thread>

#include "diskcert_version.hpp"

namespace diskcert {

namespace {

std::mutex mu;
std::optional<std::string> command;

// A word as a POSIX shell reads it back: bare when it is made of safe characters, else in single quotes.
std::string shell_word(const std::string& w) {
  const bool safe = !w.empty() && w.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_./=,:+@%") == std::string::npos;
  if (safe) return w;
  std::string q = "'";
  for (char c : w) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::optional<std::string> host() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0) return std::nullopt;
  return std::string(buf);
}

std::optional<std::string> cpu() {
  std::ifstream f("/proc/cpuinfo");
  for (std::string line; std::getline(f, line);)
    if (line.rfind("model name", 0) == 0) {
      const auto c = line.find(':');
      if (c != std::string::npos) return line.substr(line.find_first_not_of(' ', c + 1));
    }
  return std::nullopt;
}

std::optional<std::string> command_line() {
  std::lock_guard<std::mutex> g(mu);
  return command;
}

json::value opt(const std::optional<std::string>& s) { return s ? json::value(*s) : json::value(nullptr); }

}  // namespace

void set_command_line(const std::vector<std::string>& argv) {
  std::string s;
  for (const auto& w : argv) s += (s.empty() ? "" : " ") + shell_word(w);
  std::lock_guard<std::mutex> g(mu);
  command = s;
}

json::value run_json() {
  return json::object{{"command_line", opt(command_line())},
                      {"utc", utc_now()},
                      {"host", opt(host())},
                      {"cpu", opt(cpu())},
                      {"hardware_threads", static_cast<long>(std::thread::hardware_concurrency())}};
}

std::string provenance_markdown() {
  return std::string("## Provenance\n\n- Software: diskcert ") + DISKCERT_VERSION + " (commit " + DISKCERT_GIT_COMMIT + ", tree " + DISKCERT_GIT_TREE +
         "), g++ " + __VERSION__ + ", " + DISKCERT_BUILD_TYPE + " build, flags " + DISKCERT_CXX_FLAGS + ", MPFR " + mpfr_get_version() + "\n- Run: " +
         run_text() + "\n";
}

std::string run_brief() {
  const auto p = cpu();
  return utc_now() + ", " + p.value_or("cpu unknown") + ", " + std::to_string(std::thread::hardware_concurrency()) + " hardware threads";
}

std::string run_text() {
  const auto c = command_line();
  const auto h = host(), p = cpu();
  return (c ? "command `" + *c + "`, " : std::string("called from the library, ")) + utc_now() + ", host " + h.value_or("unknown") + " (" +
         p.value_or("cpu unknown") + "), " + std::to_string(std::thread::hardware_concurrency()) + " hardware threads";
}

}  // namespace diskcert
