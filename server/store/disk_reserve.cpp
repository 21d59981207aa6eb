#include "server/store/disk_reserve.h"

#include <fcntl.h>
#include <unistd.h>

#include <system_error>

namespace hotbed::server {

DiskReserve::DiskReserve(std::filesystem::path data_dir)
    : dir_(std::move(data_dir)), file_(dir_ / "disk.reserve") {
  std::lock_guard lock(mutex_);
  take();
}

bool DiskReserve::take() {
  std::error_code ec;
  if (std::filesystem::file_size(file_, ec) == kReserveBytes && !ec) return held_ = true;
  const auto space = std::filesystem::space(dir_, ec);
  if (ec || space.available < kReserveBytes + kFreeMargin) return held_ = false;
  // Blocks really allocated (posix_fallocate), not a sparse file that frees nothing.
  const int fd = ::open(file_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0) return held_ = false;
  const bool ok = ::posix_fallocate(fd, 0, static_cast<off_t>(kReserveBytes)) == 0;
  ::close(fd);
  if (!ok) std::filesystem::remove(file_, ec);
  return held_ = ok;
}

bool DiskReserve::release() {
  std::lock_guard lock(mutex_);
  std::error_code ec;
  const bool freed = std::filesystem::remove(file_, ec);
  held_ = false;
  return freed;
}

bool DiskReserve::restore() {
  std::lock_guard lock(mutex_);
  return held_ || take();
}

bool DiskReserve::room_for_new_jobs() {
  if (!restore()) return false;
  const auto free = free_bytes();
  return !free || *free >= kNewJobRoom;
}

bool DiskReserve::held() const {
  std::lock_guard lock(mutex_);
  return held_;
}

std::optional<std::uintmax_t> DiskReserve::free_bytes() const {
  std::error_code ec;
  const auto space = std::filesystem::space(dir_, ec);
  if (ec) return std::nullopt;
  return space.available;
}

}  // namespace hotbed::server
