#pragma once
// A job store of a test's own: a fresh directory under the system's temp directory (mkdtemp),
// a JobStore open in <dir>/data, and the directory removed again when the TempStore goes. It is
// used like the std::unique_ptr<JobStore> the tests held before (store_->submit(…), *store_).
// A directory or store that cannot be made throws, which GoogleTest reports as the test's
// failure with the store's error.

#include <stdlib.h>  // mkdtemp

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>

#include "server/store/job_store.h"

namespace hotbed::test_support {

class TempStore {
 public:
  /// `prefix` starts the directory's name (prefix-XXXXXX), so a left-over one says whose it is.
  explicit TempStore(const std::string& prefix = "hotbed-store") {
    std::string pattern = (std::filesystem::temp_directory_path() / (prefix + "-XXXXXX")).string();
    if (mkdtemp(pattern.data()) == nullptr) {
      throw std::runtime_error("mkdtemp " + pattern + ": " + std::strerror(errno));
    }
    root_ = pattern;
    try {
      reopen();
    } catch (...) {
      remove_root();  // no destructor runs for a constructor that throws
      throw;
    }
  }
  ~TempStore() {
    store_.reset();  // the database closed before its files go
    remove_root();
  }
  TempStore(const TempStore&) = delete;
  TempStore& operator=(const TempStore&) = delete;

  /// The temp directory; the store's data directory is root() / "data".
  const std::filesystem::path& root() const { return root_; }

  server::JobStore& store() const { return *store_; }
  server::JobStore& operator*() const { return *store_; }
  server::JobStore* operator->() const { return store_.get(); }

  /// Closes the store and opens a new one on the same data directory, as a restarted server
  /// would.
  void reopen() {
    store_.reset();
    auto opened = server::JobStore::open(root_ / "data");
    if (!opened.ok()) throw std::runtime_error(opened.error().to_string());
    store_ = std::move(*opened);
  }

 private:
  void remove_root() noexcept {
    std::error_code ignored;  // a test's clean-up; a leftover directory fails nothing
    std::filesystem::remove_all(root_, ignored);
  }

  std::filesystem::path root_;
  std::unique_ptr<server::JobStore> store_;
};

}  // namespace hotbed::test_support
