// render_command.h — `eclair render`: load the scene, apply the command line's overrides, render
// on the chosen backend with progress on stderr, write the image atomically, then the summary
// and the statistics asked for.
#pragma once

#include "app/cli_options.h"

namespace eclair {

// Returns the exit status; errors are thrown (main maps them to exit codes).
int runRender(const RenderOptions& options);

}  // namespace eclair
