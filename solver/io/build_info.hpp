// What built this binary: recorded in every run's summary.json (provenance).
#pragma once

namespace edem {

struct BuildInfo {
  const char* version;
  const char* git_commit;  // "unknown" outside a git checkout
  bool git_dirty;          // tracked files differed from the commit at build time
  const char* compiler;
  const char* build_type;
  const char* cxx_flags;
};

extern const BuildInfo kBuildInfo;

}  // namespace edem
