#pragma once
// Command-line front end.  run_cli never writes half a result: each command renders its
// whole output into a string and prints it only when it has succeeded.
//
// Exit codes: 0 success; 2 bad input or usage (one line on stderr); 3 the rounding
// self-test failed, nothing is certified; 4 a verification step failed unexpectedly; 5 undecided
// (prove, certify, plane, dashed, derive, diagram; and any command stopped by a work limit,
// "outside this release"); 6 an input/output error (a file that cannot be written, a full disk); 7 a certificate
// item fails (check, plane merge).
#include <functional>
#include <array>
#include <cstddef>
#include <map>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "util/input.hpp"
#include "check/checker.hpp"
#include "util/enum_text.hpp"

namespace diskcert {

// Bad input or usage (exit code 2): the library's input_error.
using usage_error = input_error;

// "--name value" options.  Each allowed option is listed with whether it takes a value;
// unknown, repeated or value-less options raise usage_error.
class option_map {
public:
  option_map(const std::vector<std::string>& args, const std::map<std::string, bool>& allowed);
  std::optional<std::string> get(const std::string& name) const;
  bool has(const std::string& name) const { return values_.count(name) != 0; }
private:
  std::map<std::string, std::string> values_;
};

// An option whose value is one of a few names, parsed once into its enumeration (control flow then
// reads the value, never the string): the value among `allowed` whose text is the option's, `fallback`
// when the option is absent, else usage_error "--NAME must be A, B or C, got 'x'" (in the order of `allowed`).
template <class E, std::size_t N>
E choice_option(const option_map& o, const std::string& name, const std::array<E, N>& allowed, const char* (*text)(E), E fallback) {
  const std::optional<std::string> v = o.get(name);
  if (!v) return fallback;
  if (const std::optional<E> e = enum_of_text(*v, allowed, text)) return *e;
  std::string names;
  for (std::size_t i = 0; i < N; ++i) names += (i == 0 ? "" : (i + 1 == N ? " or " : ", ")) + std::string(text(allowed[i]));
  throw usage_error("--" + name + " must be " + names + ", got '" + *v + "'");
}

// --format: text for people, JSON (the certificate), Markdown.
enum class output_format { text, json, md, csv };
inline const char* output_format_text(output_format f) {
  switch (f) {
    case output_format::text: return "text";
    case output_format::json: return "json";
    case output_format::md: return "md";
    case output_format::csv: return "csv";
  }
  return "";
}
template <std::size_t N>
output_format format_option(const option_map& o, const std::array<output_format, N>& allowed, output_format fallback) {
  return choice_option(o, "format", allowed, output_format_text, fallback);
}

// --threads N (1..256; default: every core).  Results never depend on it.
int parse_threads(const option_map& o);
// --digits N: the significant digits of enclosures in text and Markdown (records/enclosure.hpp display_digits).
void apply_digits(const option_map& o);
// Writes `text` to DIR/name (util/output.hpp: prepare_output_dir, then write_output_file); io_error (exit 6)
// if DIR is not a writable directory or cannot be created, or the file cannot be written.
void write_into(const std::string& dir, const std::string& name, const std::string& text);

// The name among `names` nearest to `given` (edit distance < 3), or empty.
std::string nearest_name(const std::string& given, const std::vector<std::string>& names);

int run_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int cmd_eval(const std::vector<std::string>& args, std::ostream& out);
int cmd_bench(const std::vector<std::string>& args, std::ostream& out);
int bench_extremes(const std::vector<std::string>& args, std::ostream& out);
int bench_error(const std::vector<std::string>& args, std::ostream& out);
int cmd_certify(const std::vector<std::string>& args, std::ostream& out);
int cmd_prove(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int cmd_derive(const std::vector<std::string>& args, std::ostream& out);
int cmd_diagram(const std::vector<std::string>& args, std::ostream& out);
int cmd_dashed(const std::vector<std::string>& args, std::ostream& out);
int cmd_regions(const std::vector<std::string>& args, std::ostream& out);
int cmd_physical(const std::vector<std::string>& args, std::ostream& out);
int cmd_table(const std::vector<std::string>& args, std::ostream& out);
int cmd_check(const std::vector<std::string>& args, std::ostream& out);
int cmd_simulate(const std::vector<std::string>& args, std::ostream& out);
int cmd_plane(const std::vector<std::string>& args, std::ostream& out);
// A driver that computes the tiles of one `plane` run on other processes (the MPI program): given the
// number of tiles and a function returning tile i's certificate text, it returns every tile's text in
// order on the process that merges and prints, and nullopt on a process that only computed tiles (it
// prints nothing).  Set once, before run_cli; without one, `plane` computes in this process.
using plane_tile_driver = std::function<std::optional<std::vector<std::string>>(int tiles, const std::function<std::string(int)>& tile)>;
void set_plane_tile_driver(plane_tile_driver d);
// The driver set (empty without one): `plane` and `regions` hand their tiles to it.
const plane_tile_driver& current_tile_driver();
// The certificate files named (files, or folders of *.json but index.json), and their check:
// 0 if every item holds, 7 at the first that fails (named on out).
std::vector<std::string> certificate_files(const std::vector<std::string>& names);
int check_certificates(const std::vector<std::string>& files, int threads, std::ostream& out, const std::string& published_file,
                       std::map<std::string, check_result>* results = nullptr);
// A folder's index.json rechecked against the folder's reports as rechecked (check_index): 0 when it
// holds or there is none, 7 when it fails (named on out).  whole_folder: every *.boxes.json in it must
// be a listed plane claim's box list (`check DIR`; `prove` checks only what it wrote).
int check_folder_index(const std::string& dir, const std::map<std::string, check_result>& results, std::ostream& out, bool whole_folder);

}  // namespace diskcert
