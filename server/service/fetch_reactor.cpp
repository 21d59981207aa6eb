#include "server/service/fetch_reactor.h"

#include <array>
#include <system_error>

#include "hotbed/core/sha256.h"
#include "server/service/rich_status.h"

namespace hotbed::server {
namespace {

class FailedFetch : public grpc::ServerWriteReactor<v1::ArtifactChunk> {
 public:
  explicit FailedFetch(const grpc::Status& status) { Finish(status); }
  void OnDone() override { delete this; }
};

constexpr std::array<const char*, 5> kArtifacts = {"results.h5", "results.xmf", "checkpoint.h5",
                                                   "case.json", "log.txt"};

}  // namespace

bool is_artifact_name(const std::string& name) {
  for (const char* a : kArtifacts) {
    if (name == a) return true;
  }
  return false;
}

bool artifact_needs_terminal(const std::string& name) { return name != "case.json"; }

grpc::ServerWriteReactor<v1::ArtifactChunk>* FetchReactor::failed(const grpc::Status& status) {
  return new FailedFetch(status);
}

FetchReactor::FetchReactor(ServiceContext& ctx, std::string owner, std::string job_id,
                           std::filesystem::path file, std::int64_t offset)
    : ctx_(ctx),
      owner_(std::move(owner)),
      job_id_(std::move(job_id)),
      file_(std::move(file)),
      offset_(offset) {}

grpc::ServerWriteReactor<v1::ArtifactChunk>* FetchReactor::start(ServiceContext& ctx,
                                                                 std::string owner,
                                                                 std::string job_id,
                                                                 std::filesystem::path file,
                                                                 std::int64_t offset) {
  auto* reactor =
      new FetchReactor(ctx, std::move(owner), std::move(job_id), std::move(file), offset);
  // The reactor lives until OnDone, which comes only after Finish(): the posted task is safe.
  ctx.io.post([reactor] { reactor->begin(); });
  return reactor;
}

void FetchReactor::begin() {
  in_.open(file_, std::ios::binary);
  if (!in_) {
    Finish(job_not_found(job_id_, "job " + job_id_ + " has no " + file_.filename().string()));
    return;
  }
  Sha256 hash;
  std::string buffer(kMaxChunkBytes, '\0');
  total_size_ = 0;
  while (in_) {
    in_.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const std::streamsize got = in_.gcount();
    if (got <= 0) break;
    hash.update(std::string_view(buffer.data(), static_cast<std::size_t>(got)));
    total_size_ += got;
  }
  sha256_ = hash.hex();
  if (offset_ > total_size_) {
    Finish(grpc::Status(grpc::StatusCode::OUT_OF_RANGE,
                        "offset " + std::to_string(offset_) + " is more than the size " +
                            std::to_string(total_size_) + " of " + file_.filename().string()));
    return;
  }
  in_.clear();
  in_.seekg(offset_);
  next();
}

void FetchReactor::next() {
  if (sent_any_ && offset_ >= total_size_) {
    Finish(grpc::Status::OK);
    return;
  }
  const std::int64_t want = std::min<std::int64_t>(kMaxChunkBytes, total_size_ - offset_);
  chunk_.Clear();
  chunk_.set_offset(offset_);
  chunk_.set_total_size(total_size_);
  chunk_.set_sha256(sha256_);
  std::string* data = chunk_.mutable_data();
  data->resize(static_cast<std::size_t>(want));
  if (want > 0) {
    in_.read(data->data(), static_cast<std::streamsize>(want));
    if (in_.gcount() != want) {
      Finish(grpc::Status(grpc::StatusCode::INTERNAL, "reading " + file_.string() +
                                                          " ended early at byte " +
                                                          std::to_string(offset_ + in_.gcount()) +
                                                          " of " + std::to_string(total_size_)));
      return;
    }
  }
  offset_ += want;
  sent_any_ = true;
  StartWrite(&chunk_);
}

void FetchReactor::OnWriteDone(bool ok) {
  if (!ok) {
    Finish(grpc::Status::CANCELLED);
    return;
  }
  ctx_.io.post([this] { next(); });  // the next chunk is read off gRPC's thread
}

void FetchReactor::OnDone() {
  ctx_.release_stream(owner_);
  delete this;
}

}  // namespace hotbed::server
