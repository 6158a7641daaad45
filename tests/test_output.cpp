// Output files: a path that is not a regular file is never destroyed.  write_output_file on a new
// path, a regular file, a symbolic link, /dev/full, a FIFO, a directory and a read-only directory; then
// every command with --out on the same kinds of paths, and "wrote" printed only when it wrote.
#define BOOST_TEST_MODULE output
#include <boost/test/unit_test.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <thread>

#include "test_support.hpp"
#include "util/input.hpp"
#include "util/output.hpp"

using namespace diskcert;
namespace fs = std::filesystem;
using testing_support::file_text;
using testing_support::run;

namespace {

bool is_char_device(const std::string& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 && S_ISCHR(st.st_mode);
}
bool is_fifo(const std::string& p) {
  struct stat st {};
  return ::lstat(p.c_str(), &st) == 0 && S_ISFIFO(st.st_mode);
}
bool throws_io_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const io_error&) {
    return true;
  }
  return false;
}
// No temporary file left beside the outputs in dir.
bool no_temporaries(const std::string& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp.") != std::string::npos) return false;
  return true;
}

// f run in a child process that cannot write into read-only directories (as root: the user nobody);
// whether f returned true there.
bool in_unprivileged_child(const std::function<bool()>& f) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) ::_exit(2);
    ::_exit(f() ? 0 : 1);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

// A read-only directory (mode 0555) under the temporary directory, reachable by the user nobody.
std::string read_only_dir(const std::string& base) {
  const std::string d = base + "/ro";
  fs::create_directories(d);
  fs::permissions(base, fs::perms::all);
  ::chmod(d.c_str(), 0555);
  return d;
}

// A reader of a FIFO on its own thread: what it read, once joined.
struct fifo_reader {
  explicit fifo_reader(const std::string& path)
      : t([this, path] {
          std::ifstream f(path);
          std::stringstream s;
          s << f.rdbuf();
          text = s.str();
        }) {}
  std::string join() {
    t.join();
    return text;
  }
  std::string text;
  std::thread t;
};

}  // namespace

BOOST_AUTO_TEST_CASE(new_paths_and_regular_files_are_replaced_whole_keeping_their_mode) {
  const std::string d = testing_support::temp_dir("output-regular");
  write_output_file(d + "/new.txt", "one\n");
  BOOST_TEST(file_text(d + "/new.txt") == "one\n");
  ::chmod((d + "/new.txt").c_str(), 0640);
  write_output_file(d + "/new.txt", "two\n");
  BOOST_TEST(file_text(d + "/new.txt") == "two\n");
  struct stat st {};
  ::stat((d + "/new.txt").c_str(), &st);
  BOOST_TEST((st.st_mode & 07777) == 0640u);
  BOOST_TEST(no_temporaries(d));
  BOOST_TEST(throws_io_error([&] { write_output_file(d + "/missing/x.txt", "x"); }));
}

BOOST_AUTO_TEST_CASE(a_symbolic_link_is_followed_to_its_target_and_stays_a_link) {
  const std::string d = testing_support::temp_dir("output-link");
  write_output_file(d + "/target.txt", "old\n");
  fs::create_symlink("target.txt", d + "/link.txt");
  write_output_file(d + "/link.txt", "new\n");
  BOOST_TEST(fs::is_symlink(d + "/link.txt"));
  BOOST_TEST(file_text(d + "/target.txt") == "new\n");
  fs::create_symlink("later.txt", d + "/dangling.txt");  // a link that leads nowhere yet: its target is created
  write_output_file(d + "/dangling.txt", "made\n");
  BOOST_TEST(fs::is_symlink(d + "/dangling.txt"));
  BOOST_TEST(file_text(d + "/later.txt") == "made\n");
  fs::create_symlink("loop.txt", d + "/loop.txt");
  BOOST_TEST(throws_io_error([&] { write_output_file(d + "/loop.txt", "x"); }));
  BOOST_TEST(no_temporaries(d));
}

BOOST_AUTO_TEST_CASE(devices_and_fifos_are_written_in_place_with_errors_reported) {
  BOOST_TEST_REQUIRE(is_char_device("/dev/full"));
  BOOST_TEST(throws_io_error([] { write_output_file("/dev/full", "x\n"); }));
  BOOST_TEST(is_char_device("/dev/full"));
  write_output_file("/dev/null", "nothing\n");
  BOOST_TEST(is_char_device("/dev/null"));
  const std::string d = testing_support::temp_dir("output-fifo");
  const std::string fifo = d + "/pipe";
  BOOST_TEST_REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  fifo_reader reader(fifo);
  write_output_file(fifo, "through the pipe\n");
  BOOST_TEST(reader.join() == "through the pipe\n");
  BOOST_TEST(is_fifo(fifo));
}

BOOST_AUTO_TEST_CASE(a_directory_or_a_read_only_directory_is_refused) {
  const std::string d = testing_support::temp_dir("output-dir");
  fs::create_directories(d + "/sub");
  BOOST_TEST(throws_io_error([&] { write_output_file(d + "/sub", "x"); }));
  BOOST_TEST(fs::is_directory(d + "/sub"));
  const std::string ro = read_only_dir(d);
  BOOST_TEST(in_unprivileged_child([&] { return throws_io_error([&] { write_output_file(ro + "/x.txt", "x"); }); }));
  BOOST_TEST(in_unprivileged_child([&] { return throws_io_error([&] { prepare_output_dir(ro); }); }));
  BOOST_TEST(!fs::exists(ro + "/x.txt"));
  BOOST_TEST(no_temporaries(ro));
  BOOST_TEST(throws_io_error([] { prepare_output_dir("/dev/full"); }));
  write_output_file(d + "/plain", "x");
  BOOST_TEST(throws_io_error([&] { prepare_output_dir(d + "/plain"); }));
}

namespace {

// A command with --out: its arguments before --out, and whether --out names a file or a folder.
struct out_command {
  std::vector<std::string> args;
  bool into_folder;
  bool cheap;  // fast enough to run to the end in a test (otherwise only the refusals before the work)
};

std::vector<std::string> with_out(std::vector<std::string> args, const std::string& out) {
  args.push_back("--out");
  args.push_back(out);
  return args;
}

std::string name_of(const out_command& c) {
  std::string s;
  for (const auto& a : c.args) s += (s.empty() ? "" : " ") + a;
  return s;
}

// Refused with exit 6 and no "wrote" on stdout.
bool refused(const testing_support::run_result& r) { return r.code == 6 && r.out.find("wrote") == std::string::npos && !r.err.empty(); }

// Every command with --out (the folder commands' tiles, claim and plane inputs made under base).
std::vector<out_command> out_commands(const std::string& base) {
  const std::string tiles = base + "/tiles";
  for (const char* t : {"0", "1"})
    BOOST_TEST_REQUIRE(run({"plane", "--region", "1", "--b-min", "0.3", "--b-max", "0.31", "--tiles", "2", "--tile", t, "--out", tiles}).code == 0);
  const std::string claim = base + "/deriv.claim";
  std::ofstream(claim) << "claim: perturbed_hamiltonian\npoints: 1.2 1.2\nv_samples: 2\nprecision: 53\ntolerance: 1e-8\n";
  return {{{"table", "--region", "1", "--points", "2"}, false, true},
          {{"plane", "merge", tiles}, false, true},
          {{"prove", claim, "--threads", "1"}, true, true},
          {{"simulate", "--region", "1", "--b", "1.2", "--iterates", "50", "--directions", "2"}, true, true},
          {{"simulate", "--region", "1", "--sweep", "1.1,1.3,2", "--iterates", "50", "--directions", "2"}, true, true},
          {{"plane", "--region", "1", "--b-min", "0.3", "--b-max", "0.31"}, true, true},
          {{"dashed", "--region", "1"}, true, false},
          {{"diagram", "--regions", "1"}, true, false},
          {{"bench", "extremes"}, true, false},
          {{"bench", "error"}, true, false}};
}

}  // namespace

BOOST_AUTO_TEST_CASE(every_out_command_refuses_a_device_a_fifo_a_file_or_a_read_only_folder_as_its_folder) {
  const std::string d = testing_support::temp_dir("output-cli-folders");
  const std::string fifo = d + "/pipe", plain = d + "/plain", ro = read_only_dir(d);
  BOOST_TEST_REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  std::ofstream(plain) << "keep\n";
  for (const auto& c : out_commands(d)) {
    if (!c.into_folder) continue;
    BOOST_TEST(refused(run(with_out(c.args, "/dev/full"))), name_of(c));
    BOOST_TEST(refused(run(with_out(c.args, fifo))), name_of(c));
    BOOST_TEST(refused(run(with_out(c.args, plain))), name_of(c));
    BOOST_TEST(in_unprivileged_child([&] { return refused(run(with_out(c.args, ro))); }), name_of(c));
  }
  BOOST_TEST(is_char_device("/dev/full"));
  BOOST_TEST(is_fifo(fifo));
  BOOST_TEST(file_text(plain) == "keep\n");
  BOOST_TEST(fs::is_empty(ro));
}

BOOST_AUTO_TEST_CASE(every_out_command_writes_through_a_link_to_its_folder) {
  const std::string d = testing_support::temp_dir("output-cli-links");
  const std::vector<out_command> commands = out_commands(d);
  for (size_t i = 0; i < commands.size(); ++i) {
    const out_command& c = commands[i];
    if (!c.into_folder || !c.cheap) continue;
    const std::string target = d + "/target-" + std::to_string(i), link = target + ".link";
    fs::remove_all(target);
    fs::create_directories(target);
    fs::create_symlink(target, link);
    BOOST_TEST(run(with_out(c.args, link)).code == 0, name_of(c));
    BOOST_TEST(fs::is_symlink(link));
    BOOST_TEST(!fs::is_empty(target), name_of(c));
    BOOST_TEST(no_temporaries(target));
  }
}

BOOST_AUTO_TEST_CASE(every_out_command_writing_a_file_handles_devices_fifos_links_and_folders) {
  const std::string d = testing_support::temp_dir("output-cli-files");
  const std::string ro = read_only_dir(d);
  for (const auto& c : out_commands(d)) {
    if (c.into_folder) continue;
    BOOST_TEST(refused(run(with_out(c.args, "/dev/full"))), name_of(c));
    BOOST_TEST(is_char_device("/dev/full"));
    BOOST_TEST(refused(run(with_out(c.args, d))), name_of(c));  // a folder
    BOOST_TEST(fs::is_directory(d));
    BOOST_TEST(in_unprivileged_child([&] { return refused(run(with_out(c.args, ro + "/x"))); }), name_of(c));
    const std::string fifo = d + "/pipe";
    fs::remove(fifo);
    BOOST_TEST_REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    fifo_reader reader(fifo);
    const auto r = run(with_out(c.args, fifo));
    const std::string got = reader.join();
    BOOST_TEST(r.code == 0, name_of(c) << ": " << r.err);
    BOOST_TEST(!got.empty(), name_of(c));
    BOOST_TEST(is_fifo(fifo));
    write_output_file(d + "/target", "old\n");
    fs::remove(d + "/link");
    fs::create_symlink("target", d + "/link");
    BOOST_TEST(run(with_out(c.args, d + "/link")).code == 0, name_of(c));
    BOOST_TEST(fs::is_symlink(d + "/link"));
    BOOST_TEST(file_text(d + "/target") != "old\n", name_of(c));
    BOOST_TEST(!file_text(d + "/target").empty(), name_of(c));
  }
}
