// buildVersion: the generated terranaut_version.h (cmake/build_version.cmake).
#include "app/build_info.h"

#include "terranaut_version.h"

namespace terranaut::app {
const char* buildVersion() {
  return TERRANAUT_BUILD_VERSION;
}
} // namespace terranaut::app
