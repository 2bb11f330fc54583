// @file replay_main.cpp: feeds files to the fuzz entry point without libFuzzer, so that the seed
// corpus and every saved crash or timeout run as ordinary tests in any build (g++ included).
// Usage: impactgen_fuzz_replay [--timeout S] [--rss-limit-mb M] FILE|DIR...
// Each input must finish within S seconds and the process must stay under M MB of resident
// memory: the limits of the fuzzer (fuzz/CMakeLists.txt). Exits 0 when every input passed.
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_entry.hpp"

namespace {

const char* g_current = "";  // the input being replayed, for the timeout message
unsigned g_timeout_s = 0;

// SIGALRM: the current input ran past the per-input limit; says which, then exits (a timeout is
// a failure, as in libFuzzer)
extern "C" void on_timeout(int) {
  const char* head = "impactgen_fuzz_replay: TIMEOUT: ";
  const char* tail = " ran past the per-input time limit (fuzz/CMakeLists.txt)\n";
  [[maybe_unused]] ssize_t w = write(STDERR_FILENO, head, std::char_traits<char>::length(head));
  w = write(STDERR_FILENO, g_current, std::char_traits<char>::length(g_current));
  w = write(STDERR_FILENO, tail, std::char_traits<char>::length(tail));
  _exit(70);
}

// the files named on the command line, directories expanded to their regular files, sorted
std::vector<std::string> input_files(const std::vector<std::string>& args) {
  std::vector<std::string> files;
  for (const std::string& a : args) {
    if (!std::filesystem::is_directory(a)) {
      files.push_back(a);
      continue;
    }
    std::vector<std::string> here;
    for (const auto& entry : std::filesystem::directory_iterator(a))
      if (entry.is_regular_file() && entry.path().filename().string()[0] != '.')
        here.push_back(entry.path().string());
    std::sort(here.begin(), here.end());
    files.insert(files.end(), here.begin(), here.end());
  }
  return files;
}

// the peak resident memory of this process so far, in MB
long peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024;  // kB on Linux
}

// runs one file through the entry point within the limits; false (with a message) when it
// cannot be read or ran past the memory limit (a crash or a timeout ends the process)
bool replay(const std::string& path, long rss_limit_mb) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "impactgen_fuzz_replay: cannot read %s\n", path.c_str());
    return false;
  }
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  g_current = path.c_str();
  std::fprintf(stderr, "replaying %s (%zu bytes)\n", path.c_str(), bytes.size());
  alarm(g_timeout_s);
  LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  alarm(0);
  if (rss_limit_mb > 0 && peak_rss_mb() > rss_limit_mb) {
    std::fprintf(stderr,
                 "impactgen_fuzz_replay: OUT OF MEMORY: %s took the process to %ld MB (limit %ld "
                 "MB, fuzz/CMakeLists.txt)\n",
                 path.c_str(), peak_rss_mb(), rss_limit_mb);
    return false;
  }
  return true;
}

}  // namespace

// parses the limits, replays every input, prints how many passed
int main(int argc, char** argv) {
  long rss_limit_mb = 0;
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--timeout" || a == "--rss-limit-mb") && i + 1 < argc) {
      const long value = std::strtol(argv[++i], nullptr, 10);
      (a == "--timeout" ? g_timeout_s = static_cast<unsigned>(value) : rss_limit_mb = value);
    } else {
      args.push_back(a);
    }
  }
  const std::vector<std::string> files = input_files(args);
  if (files.empty()) {
    std::fprintf(stderr,
                 "usage: impactgen_fuzz_replay [--timeout S] [--rss-limit-mb M] FILE|DIR...\n");
    return 2;
  }
  std::signal(SIGALRM, on_timeout);
  int failed = 0;
  for (const std::string& f : files) failed += replay(f, rss_limit_mb) ? 0 : 1;
  std::fprintf(stderr, "impactgen_fuzz_replay: %zu inputs, %d failed, peak %ld MB\n", files.size(),
               failed, peak_rss_mb());
  return failed == 0 ? 0 : 1;
}
