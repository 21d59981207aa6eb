#pragma once
// The whole way from a case file to runnable parameters, for the CLI and the server: load,
// apply the `--set` overrides, convert, validate.

#include <filesystem>
#include <string>
#include <vector>

#include "hotbed/core/error.h"
#include "hotbed/params/case_params.h"
#include "hotbed/v1/case.pb.h"

namespace hotbed::casefile {

/// A case ready to run.
struct PreparedCase {
  v1::CaseSpec spec;                 ///< as read, with the overrides applied
  params::CaseParams params;         ///< what sim::run() takes
  std::vector<FieldError> warnings;  ///< params::validate()'s warnings, worth showing
};

/// Loads `file`, applies `overrides` ("path=value") and converts; relative particle files are
/// taken from the case file's folder. Every problem of the failing stage comes back at once.
Result<PreparedCase> prepare_case(const std::filesystem::path& file,
                                  const std::vector<std::string>& overrides = {});

/// The same for a case already in memory (e.g. received by the server), with `base_dir` for
/// relative particle files.
Result<PreparedCase> prepare_case(v1::CaseSpec spec, const std::filesystem::path& base_dir,
                                  const std::vector<std::string>& overrides = {});

}  // namespace hotbed::casefile
