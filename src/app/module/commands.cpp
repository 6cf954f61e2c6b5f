#include "app/module/commands.hpp"

#include <iostream>
#include <string>
#include <vector>

#include "app/commands/compare_command.hpp"
#include "app/commands/export_command.hpp"
#include "app/commands/grade_command.hpp"
#include "app/commands/graph_command.hpp"
#include "app/commands/record_command.hpp"
#include "app/commands/render_command.hpp"
#include "app/window/viewer_app.hpp"
#include "render/user_shader.hpp"

namespace igstudio {

int runQtCommands(int argc, char** argv) {
    const std::vector<std::string> args(argv + 1, argv + argc);
    const std::string command = args.empty() ? std::string() : args.front();
    const std::vector<std::string> rest =
        args.empty() ? std::vector<std::string>()
                     : std::vector<std::string>(args.begin() + 1, args.end());
    if (command == "render") {
        return runRenderCommand(rest);
    }
    if (command == "record") {
        return runRecordCommand(rest);
    }
    if (command == "export") {
        return runExportCommand(rest);
    }
    if (command == "graph") {
        return runGraphCommand(rest);
    }
    if (command == "compare") {
        return runCompareCommand(rest);
    }
    if (command == "grade") {
        return runGradeCommand(rest);
    }
    if (command == "shader-template") {
        std::cout << userShaderTemplate();
        return 0;
    }
    return runViewerApp(argc, argv, args);
}

}  // namespace igstudio
