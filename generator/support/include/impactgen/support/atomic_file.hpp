// @file atomic_file.hpp: write the outputs of a run all at once or not at all, never through a
// link (exclusive temporaries beside each target, then rename(2), undone on failure).
#pragma once

#include <string>
#include <vector>

namespace impactgen {

// One file of a run's output: where it goes, what it holds, and the input it is made from (named
// in messages, and never overwritten by it; "" for none).
struct OutputFile {
  std::string path;
  std::string contents;
  std::string source;
};

// Why a write failed: the path concerned and what happened.
struct WriteError {
  std::string path;
  std::string message;
};

// The system calls that commit a run, rename(2) and link(2) unless a test injects failures.
struct CommitCalls {
  int (*rename)(const char* from, const char* to) = nullptr;  // a temporary over its target
  int (*link)(const char* from, const char* to) = nullptr;    // the backup of a replaced file
};

// Writes every file or none. Before anything is created it refuses two outputs with one path
// (the directory compared canonically, the name as given), an output that is a source of the
// run, a directory or other non-regular file in an output's place and an unusable output
// directory.
// Then it creates missing directories, writes each changed file to a fresh temporary beside it
// (O_CREAT | O_EXCL | O_NOFOLLOW under a short random name, .impactgen.<pid>.<hex>.tmp: a
// planted file or link is never followed, and a 255-byte output name still fits) and renames
// them over the targets; if a rename fails, the targets already replaced get their
// previous files back (kept as hard links, or as copies where the file system has none). A file
// whose content is unchanged is left alone (its mtime too). On failure `error` says why and
// nothing of the run is left: no temporary, no new directory. The temporaries and backups that a
// killed run left in an output directory (their pid is no process any more) are removed first.
bool write_files_atomically(const std::vector<OutputFile>& files, WriteError& error,
                            const CommitCalls& calls = {});

// creates `path` for writing only if nothing (not even a dangling link) is there; the file
// descriptor, or -1 with errno set
int open_new_file(const std::string& path);

// reads a whole file; false when it cannot be opened
bool read_file(const std::string& path, std::string& contents);

}  // namespace impactgen
