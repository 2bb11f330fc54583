// @file atomic_file.cpp: all-or-nothing output of a run (checks, exclusive temporaries, renames
// with backups of the files they replace).
#include "impactgen/support/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>

namespace impactgen {
namespace {

namespace fs = std::filesystem;

// One output being written: its temporary and, once made, the link keeping the file it replaces.
struct Staged {
  std::string target;
  std::string temporary;
  std::string backup;     // "" when the target did not exist
  bool replaced = false;  // the temporary has been renamed over the target
};

// the text of errno
std::string errno_text() { return std::strerror(errno); }

// how an output path is compared with the others: its directory made canonical (links and `..`
// resolved) and its name as given (rename replaces a link there, it never writes its target)
std::string output_key(const std::string& path) {
  const fs::path p(path);
  std::error_code ec;
  const fs::path dir = fs::absolute(p.parent_path().empty() ? fs::path(".") : p.parent_path(), ec);
  const fs::path canonical = fs::weakly_canonical(dir, ec);
  return ((ec ? dir.lexically_normal() : canonical) / p.filename()).string();
}

// the prefix of every temporary and backup a run makes: ".impactgen.<pid>.<16 hex>.<tag>"
constexpr const char* kScratchPrefix = ".impactgen.";

// a random name in the directory of `path`, short whatever the name of `path` (a 255-byte header
// name has room for no suffix): DIR/.impactgen.<pid>.<16 hex digits>.<tag>. The pid lets a
// later run tell the leftovers of a killed run from the files of a running one.
std::string random_name(const std::string& path, const char* tag) {
  static std::mt19937_64 random(
      std::random_device{}() ^ (static_cast<std::uint64_t>(::getpid()) << 32) ^
      static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count()));
  char name[64];
  std::snprintf(name, sizeof name, "%s%lld.%016llx.%s", kScratchPrefix,
                static_cast<long long>(::getpid()), static_cast<unsigned long long>(random()), tag);
  return (fs::path(path).parent_path() / name).string();
}

// the pid of a scratch name of this scheme (".impactgen.<pid>.<16 hex>.tmp" or ".old"), or 0
long long scratch_owner(const std::string& name) {
  const std::size_t prefix = std::strlen(kScratchPrefix);
  if (name.compare(0, prefix, kScratchPrefix) != 0) return 0;
  long long pid = 0;
  unsigned long long random = 0;
  char tag[4] = {};
  int consumed = 0;
  if (std::sscanf(name.c_str() + prefix, "%lld.%16llx.%3s%n", &pid, &random, tag, &consumed) != 3 ||
      name.size() != prefix + static_cast<std::size_t>(consumed) ||
      (std::strcmp(tag, "tmp") != 0 && std::strcmp(tag, "old") != 0))
    return 0;
  return pid > 0 ? pid : 0;
}

// removes, in every output directory, the temporaries and backups of runs that were killed
// before they could (their pid is no process now); those of a running process are kept
void remove_leftovers(const std::vector<OutputFile>& files) {
  std::set<std::string> directories;
  for (const OutputFile& file : files) {
    const fs::path dir = fs::path(file.path).parent_path();
    directories.insert(dir.empty() ? "." : dir.string());
  }
  for (const std::string& dir : directories) {
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      const long long pid = scratch_owner(it->path().filename().string());
      if (pid != 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)
        ::unlink(it->path().c_str());
    }
  }
}

// the refusal for output i, or "" when its place is usable (checked before anything is written)
std::string target_problem(const std::vector<OutputFile>& files, std::size_t i,
                           std::map<std::string, std::size_t>& seen) {
  const OutputFile& file = files[i];
  const std::string key = output_key(file.path);
  const auto [other, inserted] = seen.emplace(key, i);
  if (!inserted) {
    const std::string& first = files[other->second].source;
    return "two outputs of this run have this path" +
           (first.empty() || file.source.empty()
                ? std::string()
                : " (from " + first + " and " + file.source + ")") +
           ": give the model files different names, or generate them into different directories";
  }
  for (const OutputFile& input : files)  // any model file of the run, its own first
    if (!input.source.empty() && output_key(input.source) == key)
      return std::string("the output would overwrite ") +
             (input.source == file.source ? "its own" : "the") + " model file " + input.source;
  struct stat st {};
  if (::lstat(file.path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode))
      return "a directory is in the output's place: remove it or choose another output directory";
    if (!S_ISREG(st.st_mode) && !S_ISLNK(st.st_mode))
      return "something other than a regular file is in the output's place: remove it";
  } else if (errno == ENOTDIR) {
    return "a part of the output directory is not a directory";
  } else if (errno != ENOENT) {
    return "cannot inspect the output path: " + errno_text();
  }
  return "";
}

// checks every output's place; false with `error` set at the first refusal
bool check_targets(const std::vector<OutputFile>& files, WriteError& error) {
  std::map<std::string, std::size_t> seen;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const std::string problem = target_problem(files, i, seen);
    if (!problem.empty()) {
      error = {files[i].path, problem};
      return false;
    }
  }
  return true;
}

// creates the missing output directories; `created` lists the new ones, deepest last
bool create_directories(const std::vector<OutputFile>& files, std::vector<fs::path>& created,
                        WriteError& error) {
  for (const OutputFile& file : files) {
    const fs::path dir = fs::path(file.path).parent_path();
    if (dir.empty()) continue;
    std::vector<fs::path> missing;  // dir and its missing ancestors, deepest first
    std::error_code ec;
    for (fs::path d = dir; !d.empty() && !fs::exists(fs::symlink_status(d, ec));
         d = d.parent_path()) {
      missing.push_back(d);
      if (d == d.parent_path()) break;
    }
    fs::create_directories(dir, ec);
    if (ec) {
      error = {dir.string(), "cannot create the output directory: " + ec.message()};
      return false;
    }
    created.insert(created.end(), missing.rbegin(), missing.rend());
  }
  return true;
}

// removes the directories this run created (only if still empty), deepest first
void remove_directories(const std::vector<fs::path>& created) {
  for (auto d = created.rbegin(); d != created.rend(); ++d) ::rmdir(d->c_str());
}

// reads the regular file (not a link, not a FIFO) at `path`; false when there is none
bool read_regular(const std::string& path, std::string& text, struct stat& st) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return false;
  bool ok = ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode);
  text.assign(ok ? static_cast<std::size_t>(st.st_size) : 0, '\0');
  std::size_t at = 0;
  while (ok) {
    if (at == text.size()) text.resize(at + 4096);  // the file grew since fstat
    const ssize_t n = ::read(fd, text.data() + at, text.size() - at);
    if (n < 0 && errno == EINTR) continue;
    ok = n >= 0;
    if (n <= 0) break;
    at += static_cast<std::size_t>(n);
  }
  ::close(fd);
  text.resize(at);
  return ok;
}

// true when `path` is a regular file (not a link) holding exactly `contents`
bool holds(const std::string& path, const std::string& contents) {
  std::string text;
  struct stat st {};
  return read_regular(path, text, st) && text == contents;
}

// writes all of `contents` to `fd`, flushes it to disk and closes it; false with errno set
bool write_and_close(int fd, const std::string& contents) {
  for (std::size_t at = 0; at < contents.size();) {
    const ssize_t n = ::write(fd, contents.data() + at, contents.size() - at);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int saved = errno;
      ::close(fd);
      errno = n < 0 ? saved : EIO;
      return false;
    }
    at += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 && errno != EINVAL) {
    const int saved = errno;
    ::close(fd);
    errno = saved;
    return false;
  }
  return ::close(fd) == 0;
}

// writes `contents` to a new temporary beside `target`; its name, or "" with `error` set
std::string stage(const std::string& target, const std::string& contents, WriteError& error) {
  for (int attempt = 0; attempt < 64; ++attempt) {
    std::string temporary = random_name(target, "tmp");
    const int fd = open_new_file(temporary);
    if (fd < 0 && errno == EEXIST) continue;  // a name taken (or planted): draw another
    if (fd < 0 || !write_and_close(fd, contents)) {
      error = {target, "cannot write the temporary " + temporary + ": " + errno_text()};
      if (fd >= 0) ::unlink(temporary.c_str());
      return "";
    }
    return temporary;
  }
  error = {target,
           "cannot create a temporary beside it: 64 random names were all taken; remove "
           "stale files named " +
               std::string(kScratchPrefix) + "*.tmp there"};
  return "";
}

// a copy of the file or link at `target` under a new name beside it, for file systems without
// hard links; the name, or "" with errno set
std::string copy_previous(const std::string& target, const struct stat& st) {
  std::string text;
  struct stat file {};
  if (S_ISLNK(st.st_mode)) {
    text.resize(static_cast<std::size_t>(st.st_size) + 1);
    const ssize_t n = ::readlink(target.c_str(), text.data(), text.size());
    if (n < 0) return "";
    text.resize(static_cast<std::size_t>(n));
  } else if (!read_regular(target, text, file)) {
    return "";
  }
  for (int attempt = 0; attempt < 64; ++attempt) {
    std::string copy = random_name(target, "old");
    if (S_ISLNK(st.st_mode)) {
      if (::symlink(text.c_str(), copy.c_str()) == 0) return copy;
      if (errno != EEXIST) return "";
      continue;
    }
    const int fd = open_new_file(copy);
    if (fd < 0 && errno == EEXIST) continue;
    if (fd >= 0 && ::fchmod(fd, file.st_mode & 07777) == 0 && write_and_close(fd, text))
      return copy;
    const int saved = errno;
    if (fd >= 0) ::unlink(copy.c_str());
    errno = saved;
    return "";
  }
  errno = EEXIST;
  return "";
}

// keeps the file at the target (if any) under a second name, so that a failed run can put it
// back: a hard link (link(2) never follows a link), else a copy; false with `error` set
bool keep_previous(Staged& s, const CommitCalls& calls, WriteError& error) {
  struct stat st {};
  if (::lstat(s.target.c_str(), &st) != 0) return true;  // nothing to keep
  for (int attempt = 0; attempt < 64; ++attempt) {
    const std::string backup = random_name(s.target, "old");
    if (calls.link(s.target.c_str(), backup.c_str()) == 0) {
      s.backup = backup;
      return true;
    }
    if (errno != EEXIST) break;
  }
  // ENOTSUP and EOPNOTSUPP are one value on Linux, two on other systems
  // NOLINTNEXTLINE(misc-redundant-expression)
  if (errno == EPERM || errno == ENOTSUP || errno == EOPNOTSUPP || errno == EMLINK) {
    s.backup = copy_previous(s.target, st);
    if (!s.backup.empty()) return true;
  }
  error = {s.target, "cannot keep the previous file while replacing it: " + errno_text()};
  return false;
}

// undoes a failed commit: puts back the previous files, removes the new ones and every
// temporary and backup; `message` gains what could not be undone
void roll_back(std::vector<Staged>& staged, std::string& message) {
  for (Staged& s : staged) {
    if (s.replaced) {
      const bool back = s.backup.empty() ? ::unlink(s.target.c_str()) == 0
                                         : ::rename(s.backup.c_str(), s.target.c_str()) == 0;
      if (!back) message += "; could not restore " + s.target + ": " + errno_text();
      if (back) s.backup.clear();
    }
    if (!s.replaced) ::unlink(s.temporary.c_str());
    if (!s.backup.empty()) ::unlink(s.backup.c_str());
  }
}

// renames every temporary over its target, or none of them in the end
bool commit(std::vector<Staged>& staged, const CommitCalls& calls, WriteError& error) {
  for (Staged& s : staged) {
    if (!keep_previous(s, calls, error)) {
      roll_back(staged, error.message);
      return false;
    }
    if (calls.rename(s.temporary.c_str(), s.target.c_str()) != 0) {
      error = {s.target, "cannot replace the file: " + errno_text()};
      roll_back(staged, error.message);
      return false;
    }
    s.replaced = true;
  }
  for (const Staged& s : staged)
    if (!s.backup.empty()) ::unlink(s.backup.c_str());
  return true;
}

}  // namespace

int open_new_file(const std::string& path) {
  return ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
}

bool write_files_atomically(const std::vector<OutputFile>& files, WriteError& error,
                            const CommitCalls& calls) {
  if (!check_targets(files, error)) return false;
  remove_leftovers(files);
  std::vector<fs::path> created;
  if (!create_directories(files, created, error)) {
    remove_directories(created);
    return false;
  }
  std::vector<Staged> staged;
  for (const OutputFile& file : files) {
    if (holds(file.path, file.contents)) continue;  // unchanged: keep it and its mtime
    Staged s;
    s.target = file.path;
    s.temporary = stage(file.path, file.contents, error);
    if (s.temporary.empty()) {
      roll_back(staged, error.message);
      remove_directories(created);
      return false;
    }
    staged.push_back(s);
  }
  CommitCalls system = calls;
  if (!system.rename)
    system.rename = [](const char* from, const char* to) { return ::rename(from, to); };
  if (!system.link) system.link = [](const char* from, const char* to) { return ::link(from, to); };
  if (!commit(staged, system, error)) {
    remove_directories(created);
    return false;
  }
  return true;
}

bool read_file(const std::string& path, std::string& contents) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  contents = s.str();
  return true;
}

}  // namespace impactgen
