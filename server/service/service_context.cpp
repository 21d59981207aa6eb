#include "server/service/service_context.h"

#include <vector>

#include "server/service/watch_reactor.h"

namespace hotbed::server {

bool ServiceContext::acquire_stream(const std::string& identity) {
  std::lock_guard lock(mutex_);
  int& mine = streams_by_identity_[identity];
  if ((options.max_streams > 0 && streams_ >= options.max_streams) ||
      (options.max_streams_per_identity > 0 && mine >= options.max_streams_per_identity)) {
    return false;
  }
  ++streams_;
  ++mine;
  return true;
}

int ServiceContext::open_streams() {
  std::lock_guard lock(mutex_);
  return streams_;
}

void ServiceContext::release_stream(const std::string& identity) {
  std::lock_guard lock(mutex_);
  --streams_;
  auto it = streams_by_identity_.find(identity);
  if (it != streams_by_identity_.end() && --it->second <= 0) streams_by_identity_.erase(it);
}

void ServiceContext::add_watch(std::uint64_t id, std::weak_ptr<WatchReactor> reactor) {
  std::lock_guard lock(mutex_);
  watches_.emplace(id, std::move(reactor));
}

void ServiceContext::remove_watch(std::uint64_t id) {
  std::lock_guard lock(mutex_);
  watches_.erase(id);
}

void ServiceContext::end_watches() {
  std::vector<std::shared_ptr<WatchReactor>> open;
  {
    std::lock_guard lock(mutex_);
    for (const auto& [id, weak] : watches_) {
      if (auto r = weak.lock()) open.push_back(std::move(r));
    }
  }
  for (const auto& r : open) r->shut_down();
}

double ServiceContext::measured_throughput() const {
  if (!options.throughput) return 0.0;
  const double t = options.throughput();
  return t > 0.0 ? t : 0.0;
}

}  // namespace hotbed::server
