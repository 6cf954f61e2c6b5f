#pragma once

// Each QTest suite of the window runs from the one main(); these run the suites kept in their
// own files and return their failure counts.
namespace igstudio {

int runLightingWindowTests(int argc, char** argv);

}  // namespace igstudio
