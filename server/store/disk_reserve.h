#pragma once
// Room kept in reserve on the data directory's disk, so that a full disk is recorded rather
// than hidden: DATA/disk.reserve holds kReserveBytes. When a write of the job store finds the
// disk full (SQLITE_FULL), the store releases the reserve and tries once more, so the write
// that says what went wrong (a job's FAILED state and its reason) gets to the database. New
// jobs are refused (RESOURCE_EXHAUSTED) while the reserve is not held (taking it back needs
// kReserveBytes free beyond kFreeMargin) or less than kNewJobRoom is free beside it (the engine
// refuses to write into the last few MiB); everything stored stays readable meanwhile.

#include <cstdint>
#include <filesystem>
#include <mutex>
#include <optional>

namespace hotbed::server {

class DiskReserve {
 public:
  static constexpr std::uintmax_t kReserveBytes = 4u << 20;  ///< [bytes]
  static constexpr std::uintmax_t kFreeMargin = 1u << 20;    ///< [bytes]
  static constexpr std::uintmax_t kNewJobRoom = 8u << 20;    ///< [bytes]

  /// The reserve file DIR/disk.reserve; takes it at once if the disk has room.
  explicit DiskReserve(std::filesystem::path data_dir);

  /// Frees the reserve; whether there was one to free.
  bool release();

  /// Takes the reserve back when the disk has room for it and kFreeMargin more; whether it is
  /// held now.
  bool restore();

  /// Whether the reserve is held (the disk has not filled since, or has room again).
  bool held() const;

  /// Whether a new job may be taken: the reserve held (restore()) and kNewJobRoom free.
  bool room_for_new_jobs();

  /// Free bytes on the disk of the data directory (for a caller); nullopt if unknown.
  std::optional<std::uintmax_t> free_bytes() const;

  const std::filesystem::path& file() const { return file_; }

 private:
  bool take();  // with mutex_ held

  std::filesystem::path dir_, file_;
  mutable std::mutex mutex_;
  bool held_ = false;
};

}  // namespace hotbed::server
