// AtomicFile: write a file so that the target either keeps its old content or gets the complete
// new content, never a partial file.
//
// The bytes go to a temporary file in the target's own folder (".<name>.tmp.<pid>", so that the
// final rename stays on one file system and is atomic), which is flushed, fsync'ed, closed and
// renamed over the target by commit(). If the object is destroyed without commit (an exception
// in the writer, an early return) the temporary file is removed and the target is untouched.
//
// Writes are buffered (1 MiB) and issued with write(2); every failure (missing folder, no
// permission, disk full, I/O error) throws WriteError naming the target file and the system's
// reason. Several files that belong together (TetGen .node/.ele/.face) are written each to its
// own AtomicFile and published with commit_all(): all are finished (flushed and closed, where a
// full disk shows) before the first rename, so a failed write publishes none of them.
// Every byte written is also hashed (FNV-1a 64, core/hash.hpp) as it arrives, so the hash of
// the published content is known without reading the file back (content_hash()).
// Not thread-safe: one AtomicFile is used by one thread.
//
// Signals: every live temporary file is also listed in a fixed table that a signal handler can
// read (the one piece of process-wide state in io, because a handler can reach nothing else).
// remove_temporaries_on_signals(), called once by the program, makes SIGINT, SIGTERM, SIGHUP
// and SIGQUIT remove them and then end the process as the signal would have; and SIGXFSZ
// (file size limit) ignored, so that the write fails with EFBIG and throws WriteError like a
// full disk. SIGKILL cannot be caught: its temporaries stay (named ".<name>.tmp.<pid>").
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "core/error.hpp"
#include "core/hash.hpp"

namespace tetfront {

// A file could not be written. It is an InputError (exit code 2: the user must fix the path,
// the permissions or the free space) whose location names the target file.
class WriteError : public InputError {
 public:
  WriteError(const std::filesystem::path& target, std::string message);
};

class AtomicFile {
 public:
  // Creates the temporary file next to `target`. Throws WriteError if it cannot.
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(std::string_view bytes);
  void write(const void* data, std::size_t size) {
    write(std::string_view(static_cast<const char*>(data), size));
  }

  // Flushes, fsyncs and closes the temporary file (where a full disk is detected), then renames
  // it over the target. Throws WriteError on failure; the temporary file is then removed.
  void commit();

  // commit() split in two, for commit_all(): finish() flushes and closes, publish() renames.
  void finish();
  void publish();

  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& temporary() const { return temporary_; }

  // FNV-1a 64 of every byte written so far (after commit: of the published file, equal to
  // fnv1a64 of its content) and their count.
  std::uint64_t content_hash() const { return hash_; }
  std::uint64_t bytes_written() const { return bytes_; }
  bool published() const { return published_; }

 private:
  void flush_buffer();
  void write_all(const char* data, std::size_t size);
  void discard() noexcept;

  std::filesystem::path target_;
  std::filesystem::path temporary_;
  std::string buffer_;
  std::uint64_t hash_ = kFnvOffset;
  std::uint64_t bytes_ = 0;
  int fd_ = -1;
  int slot_ = -1;  // in the signal handler's table, or -1
  bool finished_ = false;
  bool published_ = false;
};

// The whole of `text` written to `target` through an AtomicFile, committed.
void write_file_atomically(const std::filesystem::path& target, std::string_view text);

// Installs the signal handlers described above (idempotent). For programs, not for libraries.
void remove_temporaries_on_signals();

// How many temporary files are live (listed for the signal handler): for tests.
std::size_t live_temporary_count();

// Finishes every file, then publishes them in order: either all targets are replaced or (if
// any write fails) none is. A rename failure after the first (practically only a vanished
// folder) can leave the earlier targets replaced; the error says which.
void commit_all(std::span<AtomicFile* const> files);

// A published file: where it is, its size and the FNV-1a 64 hash of its content, as the writer
// computed them (no second read of the file).
struct WrittenFile {
  std::filesystem::path path;
  std::uint64_t bytes = 0;
  std::uint64_t fnv1a64 = kFnvOffset;

  std::string fnv1a64_hex() const { return fnv1a64_hex_digits(fnv1a64); }  // as file_fnv1a64 prints it
};

// The record of a committed file (InternalError if it was not committed).
WrittenFile written_file(const AtomicFile& file);

}  // namespace tetfront
