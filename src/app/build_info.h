// The build's version string (git describe at build time), kept behind a function so only one file
// recompiles when it changes.
#pragma once

namespace terranaut::app {
const char* buildVersion();
} // namespace terranaut::app
