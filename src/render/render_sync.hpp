#pragma once

namespace igstudio {

// Blocks until the GPU has finished every command issued so far (for honest frame times).
void waitForGpu();

}  // namespace igstudio
