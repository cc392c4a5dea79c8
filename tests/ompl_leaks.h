#pragma once
// OMPL 1.5.2's LazyPRM (CVE-2021-41490) and QRRT leak states of their
// graphs. A test that runs one of them holds an OmplLeaksIgnored for the
// planner's name while it plans, so that LeakSanitizer reports only leaks
// that are not OMPL's. (A suppression file cannot name them: OMPL is built
// without frame pointers, so the leak's stack ends in allocState.)

#include <optional>
#include <string>

#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/lsan_interface.h>
#endif

namespace qmp::test {

/// Whether OMPL's planner of this qmp name leaks its states.
inline bool leaksInOmpl(const std::string& planner) {
  return planner == "qrrt" || planner == "lazyprm";
}

/// Allocations made while it lives are not reported as leaks, for a planner
/// that leaksInOmpl(); nothing for the others, or without AddressSanitizer.
class OmplLeaksIgnored {
 public:
  explicit OmplLeaksIgnored(const std::string& planner) {
#if defined(__SANITIZE_ADDRESS__)
    if (leaksInOmpl(planner)) disabler_.emplace();
#else
    (void)planner;
#endif
  }

 private:
#if defined(__SANITIZE_ADDRESS__)
  std::optional<__lsan::ScopedDisabler> disabler_;
#endif
};

}  // namespace qmp::test
