#pragma once
// Counts every gRPC call the server finishes and times it, for ServerMetrics
// (hotbed_rpc_requests_total, hotbed_rpc_duration_seconds): a server interceptor that notes
// the status the call is answered with and reports when the call is over.

#include <grpcpp/support/server_interceptor.h>

#include "server/metrics/server_metrics.h"

namespace hotbed::server {

class RpcMetricsInterceptorFactory final
    : public grpc::experimental::ServerInterceptorFactoryInterface {
 public:
  explicit RpcMetricsInterceptorFactory(ServerMetrics& metrics) : metrics_(metrics) {}
  grpc::experimental::Interceptor* CreateServerInterceptor(
      grpc::experimental::ServerRpcInfo* info) override;

 private:
  ServerMetrics& metrics_;
};

}  // namespace hotbed::server
