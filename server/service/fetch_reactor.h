#pragma once
// The FetchArtifact stream of one call: one artifact file from an offset to its end in chunks
// of at most 1 MiB, each with the file's total size and SHA-256. The checksum is computed on
// the service's TaskRunner, not on the gRPC thread that took the call; each later chunk is read
// in OnWriteDone, one write in flight at a time.

#include <grpcpp/grpcpp.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "hotbed/v1/service.pb.h"
#include "server/service/service_context.h"

namespace hotbed::server {

/// The artifact names FetchArtifact serves.
bool is_artifact_name(const std::string& name);

/// Whether an artifact is served before its job is terminal (only case.json).
bool artifact_needs_terminal(const std::string& name);

/// Most data bytes in one ArtifactChunk: 1 MiB.
inline constexpr std::int64_t kMaxChunkBytes = 1 << 20;

class FetchReactor : public grpc::ServerWriteReactor<v1::ArtifactChunk> {
 public:
  /// A reactor that ends the call at once with `status`.
  static grpc::ServerWriteReactor<v1::ArtifactChunk>* failed(const grpc::Status& status);

  /// Streams `file` from `offset` (>= 0). The caller took a stream slot for `owner`, which the
  /// reactor gives back when done.
  static grpc::ServerWriteReactor<v1::ArtifactChunk>* start(ServiceContext& ctx, std::string owner,
                                                            std::string job_id,
                                                            std::filesystem::path file,
                                                            std::int64_t offset);

  void OnWriteDone(bool ok) override;
  void OnDone() override;

 private:
  FetchReactor(ServiceContext& ctx, std::string owner, std::string job_id,
               std::filesystem::path file, std::int64_t offset);
  /// Hashes the file, checks the offset, sends the first chunk (on the runner).
  void begin();
  /// Reads and writes the next chunk, or finishes after the last.
  void next();

  ServiceContext& ctx_;
  const std::string owner_;
  const std::string job_id_;
  const std::filesystem::path file_;
  std::int64_t offset_;
  std::int64_t total_size_ = 0;
  std::string sha256_;
  std::ifstream in_;
  bool sent_any_ = false;
  v1::ArtifactChunk chunk_;
};

}  // namespace hotbed::server
