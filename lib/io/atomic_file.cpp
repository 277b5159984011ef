#include "io/atomic_file.hpp"

#include "io/detail/text_cursor.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <csignal>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include <fmt/format.h>

namespace tetfront {

namespace {

constexpr std::size_t kBufferBytes = std::size_t{1} << 20;
constexpr int kMaxNameAttempts = 1000;

std::string system_reason(int error_number) { return std::strerror(error_number); }

// The live temporaries, for the signal handler: a fixed table of paths (no allocation, readable
// from a handler). A slot is claimed by a compare-exchange on `state` (0 free, 1 being filled,
// 2 listed); the handler unlinks only listed slots. More live temporaries than slots (a run
// writes a handful) are simply not listed.
constexpr int kSignalSlots = 64;
constexpr std::size_t kSlotPathBytes = 4096;
struct TemporarySlot {
  std::atomic<int> state{0};
  char path[kSlotPathBytes];
};
TemporarySlot g_temporaries[kSignalSlots];

int list_temporary(const std::filesystem::path& path) noexcept {
  const std::string& text = path.native();
  if (text.size() >= kSlotPathBytes) return -1;
  for (int i = 0; i < kSignalSlots; ++i) {
    int expected = 0;
    if (!g_temporaries[i].state.compare_exchange_strong(expected, 1)) continue;
    std::memcpy(g_temporaries[i].path, text.c_str(), text.size() + 1);
    g_temporaries[i].state.store(2);
    return i;
  }
  return -1;
}

void unlist_temporary(int slot) noexcept {
  if (slot >= 0) g_temporaries[slot].state.store(0);
}

extern "C" void remove_temporaries_and_reraise(int signal_number) {
  for (TemporarySlot& slot : g_temporaries)
    if (slot.state.load() == 2) ::unlink(slot.path);
  struct sigaction action {};
  action.sa_handler = SIG_DFL;
  sigemptyset(&action.sa_mask);
  ::sigaction(signal_number, &action, nullptr);
  ::raise(signal_number);
}

}  // namespace

WriteError::WriteError(const std::filesystem::path& target, std::string message)
    : InputError(location_in(target.string()), std::move(message)) {}

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
  if (target_.filename().empty()) throw WriteError(target_, "cannot write: the path names a folder, not a file");
  std::error_code error;
  if (std::filesystem::is_directory(target_, error)) throw WriteError(target_, "cannot write: a folder of that name exists");
  const std::filesystem::path folder = target_.parent_path();
  const std::string stem = fmt::format(".{}.tmp.{}", target_.filename().string(), ::getpid());
  // Two writers of the same target in one process get ".1", ".2"... appended (O_EXCL).
  for (int attempt = 0; attempt < kMaxNameAttempts; ++attempt) {
    const std::string name = attempt == 0 ? stem : fmt::format("{}.{}", stem, attempt);
    temporary_ = folder.empty() ? std::filesystem::path(name) : folder / name;
    fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd_ >= 0) break;
    if (errno != EEXIST) {
      const int error_number = errno;
      // ENOENT also comes from folders that exist but take no new files (/proc/sys).
      if (error_number == ENOENT && !std::filesystem::is_directory(folder.empty() ? "." : folder, error))
        throw WriteError(target_, fmt::format("cannot write: folder '{}' does not exist", folder.string()));
      throw WriteError(target_, fmt::format("cannot write: no file can be created in folder '{}' ({})",
                                            folder.empty() ? "." : folder.string(), system_reason(error_number)));
    }
  }
  slot_ = list_temporary(temporary_);
  if (fd_ < 0) throw WriteError(target_, "cannot write: no free temporary file name");
  buffer_.reserve(kBufferBytes);
}

AtomicFile::~AtomicFile() {
  if (!published_) discard();
}

void AtomicFile::discard() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!temporary_.empty()) ::unlink(temporary_.c_str());
  unlist_temporary(slot_);
  slot_ = -1;
}

void AtomicFile::write(std::string_view bytes) {
  if (finished_) throw InternalError("AtomicFile::write after finish: " + target_.string());
  hash_ = fnv1a64(bytes, hash_);
  bytes_ += bytes.size();
  if (buffer_.size() + bytes.size() > kBufferBytes) flush_buffer();
  if (bytes.size() >= kBufferBytes) {
    write_all(bytes.data(), bytes.size());  // a large block bypasses the buffer
    return;
  }
  buffer_.append(bytes);
}

void AtomicFile::flush_buffer() {
  write_all(buffer_.data(), buffer_.size());
  buffer_.clear();
}

void AtomicFile::write_all(const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t written = ::write(fd_, data, size);
    if (written < 0) {
      if (errno == EINTR) continue;
      const int error_number = errno;
      discard();
      throw WriteError(target_, "cannot write: " + system_reason(error_number));
    }
    data += written;
    size -= static_cast<std::size_t>(written);
  }
}

void AtomicFile::finish() {
  if (finished_) return;
  flush_buffer();
  // fsync before rename: after a crash the target holds either the old or the new content.
  if (::fsync(fd_) != 0 && errno != EINVAL && errno != EROFS) {
    const int error_number = errno;
    discard();
    throw WriteError(target_, "cannot write: " + system_reason(error_number));
  }
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) {
    const int error_number = errno;
    discard();
    throw WriteError(target_, "cannot write: " + system_reason(error_number));
  }
  finished_ = true;
}

void AtomicFile::publish() {
  if (!finished_) throw InternalError("AtomicFile::publish before finish: " + target_.string());
  if (published_) return;
  if (std::rename(temporary_.c_str(), target_.c_str()) != 0) {
    const int error_number = errno;
    discard();
    throw WriteError(target_, "cannot replace the file: " + system_reason(error_number));
  }
  published_ = true;
  unlist_temporary(slot_);
  slot_ = -1;
}

void AtomicFile::commit() {
  finish();
  publish();
}

void commit_all(std::span<AtomicFile* const> files) {
  for (AtomicFile* file : files) file->finish();
  for (AtomicFile* file : files) file->publish();
}

void remove_temporaries_on_signals() {
  struct sigaction action {};
  action.sa_handler = remove_temporaries_and_reraise;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;
  for (int signal_number : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) ::sigaction(signal_number, &action, nullptr);
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  ::sigaction(SIGXFSZ, &ignore, nullptr);
}

std::size_t live_temporary_count() {
  std::size_t count = 0;
  for (const TemporarySlot& slot : g_temporaries) count += slot.state.load() == 2 ? 1 : 0;
  return count;
}

WrittenFile written_file(const AtomicFile& file) {
  if (!file.published()) throw InternalError("written_file before commit: " + file.target().string());
  return {file.target(), file.bytes_written(), file.content_hash()};
}

void write_file_atomically(const std::filesystem::path& target, std::string_view text) {
  AtomicFile out(target);
  out.write(text);
  out.commit();
}

}  // namespace tetfront
