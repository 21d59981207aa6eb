#pragma once
// A job's stored progress (JobStore's JobProgress) and service.proto's JobProgress, both ways:
// the service answers with it, a remote worker reports it, the server stores what it reports.

#include "hotbed/v1/service.pb.h"
#include "server/store/job_store.h"

namespace hotbed::server {

/// The stored progress into its message (the fields the store keeps; the rest untouched).
void copy_progress(const JobProgress& progress, v1::JobProgress& out);

/// The fields of a JobProgress message that the store keeps.
JobProgress stored_progress(const v1::JobProgress& progress);

}  // namespace hotbed::server
