#include "hotbed/case/prepared_case.h"

#include "hotbed/case/case_loader.h"
#include "hotbed/case/overrides.h"
#include "hotbed/case/to_params.h"
#include "hotbed/params/validate.h"

namespace hotbed::casefile {

Result<PreparedCase> prepare_case(const std::filesystem::path& file,
                                  const std::vector<std::string>& overrides) {
  Result<v1::CaseSpec> spec = load_case(file);
  if (!spec) return spec.error();
  return prepare_case(std::move(*spec), file.parent_path(), overrides);
}

Result<PreparedCase> prepare_case(v1::CaseSpec spec, const std::filesystem::path& base_dir,
                                  const std::vector<std::string>& overrides) {
  if (Status s = apply_overrides(spec, overrides); !s) return s.error();
  Result<params::CaseParams> p = to_params(spec, base_dir);
  if (!p) return p.error();
  PreparedCase out;
  out.warnings = params::validate(*p).warnings;
  out.params = std::move(*p);
  out.spec = std::move(spec);
  return out;
}

}  // namespace hotbed::casefile
