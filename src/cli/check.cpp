// diskcert check FILE.json... | DIR: re-verify certificates from their JSON alone (check/checker.hpp).
// A folder is checked file by file: every claim report (*.json but index.json) in it; a plane claim's
// box list (*.boxes.json) is checked through its claim report, not again on its own.
// Exit codes: 0 every item of every certificate holds; 7 an item fails (the first one is named);
// 2 a file that cannot be read, is not JSON (a key repeated in one object included) or is of no
// certificate kind diskcert writes.
#include <algorithm>
#include <chrono>
#include <filesystem>

#include "certify/certify.hpp"
#include "check/checker.hpp"
#include "cli/cli.hpp"
#include "util/input.hpp"
#include "util/progress.hpp"

namespace fs = std::filesystem;

namespace diskcert {

std::vector<std::string> certificate_files(const std::vector<std::string>& names) {
  std::vector<std::string> files;
  for (const auto& n : names) {
    if (fs::is_directory(n)) {
      std::vector<std::string> in;
      for (const auto& e : fs::directory_iterator(n))
        if (const std::string name = e.path().filename().string();
            e.path().extension() == ".json" && name != "index.json" && !(name.size() > 11 && name.ends_with(".boxes.json")))
          in.push_back(e.path().string());
      std::sort(in.begin(), in.end());
      if (in.empty()) throw usage_error("no certificates (*.json) in " + n);
      files.insert(files.end(), in.begin(), in.end());
    } else if (fs::is_regular_file(n)) {
      files.push_back(n);
    } else {
      throw usage_error(n + " is neither a certificate file nor a folder of them");
    }
  }
  return files;
}

int check_certificates(const std::vector<std::string>& files, int threads, std::ostream& out, const std::string& published_file,
                       std::map<std::string, check_result>* results) {
  std::map<std::string, std::shared_ptr<const certify_result>> cache;
  check_options co;
  co.threads = threads;
  co.published_file = published_file;
  co.cache = &cache;
  progress_line progress("diskcert check");  // stderr, on a terminal only
  const auto start = std::chrono::steady_clock::now();
  for (size_t i = 0; i < files.size(); ++i) {
    const std::string& f = files[i];
    if (progress.enabled()) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      progress("file " + std::to_string(i + 1) + " of " + std::to_string(files.size()) + ", " + std::to_string(static_cast<long>(s)) + " s: " + f);
    }
    check_result r;
    try {
      r = check_file(f, co);
    } catch (const std::invalid_argument& e) {
      throw usage_error(f + ": " + e.what());
    }
    progress.clear();
    if (r.failed == check_item::not_a_certificate) throw usage_error(f + ": " + r.detail);
    if (!r.ok()) {
      out << f << ": FAILED at " << check_item_text(r.failed) << ": " << r.detail << "\n";
      return 7;
    }
    if (results) results->emplace(f, r);
    out << f << ": ok (" << r.items << (r.items == 1 ? " item" : " items") << " rechecked"
        << (r.reused ? "; its certificate was rechecked with an earlier file" : "") << ")\n";
  }
  return 0;
}

int check_folder_index(const std::string& dir, const std::map<std::string, check_result>& results, std::ostream& out, bool whole_folder) {
  const fs::path index = fs::path(dir) / "index.json";
  std::map<std::string, check_result> in_dir;
  for (const auto& [path, r] : results)
    if (fs::path(path).parent_path() == fs::path(dir)) in_dir.emplace(fs::path(path).filename().string(), r);
  std::vector<std::string> names;
  if (whole_folder)
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  const std::optional<std::string> text = try_read_text_file(index.string());
  if (!text) return 0;  // a folder of certificates without an index
  check_result r;
  try {
    r = check_index(json::parse(*text), in_dir, names);
  } catch (const std::invalid_argument& e) {
    throw usage_error(index.string() + ": " + e.what());
  }
  if (!r.ok()) {
    out << index.string() << ": FAILED at " << check_item_text(r.failed) << ": " << r.detail << "\n";
    return 7;
  }
  out << index.string() << ": ok (" << r.items << " entries, each the rechecked claim and verdict of its report)\n";
  return 0;
}

int cmd_check(const std::vector<std::string>& args, std::ostream& out) {
  std::vector<std::string> names, opts;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i].rfind("--", 0) == 0) { opts.assign(args.begin() + static_cast<long>(i), args.end()); break; }
    names.push_back(args[i]);
  }
  if (names.empty()) throw usage_error("usage: diskcert check FILE.json...|DIR [--threads N] [--published FILE]");
  const option_map o(opts, {{"threads", true}, {"published", true}});
  std::map<std::string, check_result> results;
  const std::vector<std::string> files = certificate_files(names);
  if (const int rc = check_certificates(files, parse_threads(o), out, o.get("published").value_or(default_published_path()), &results)) return rc;
  for (const auto& n : names)
    if (fs::is_directory(n))
      if (const int rc = check_folder_index(n, results, out, true)) return rc;
  return 0;
}

}  // namespace diskcert
