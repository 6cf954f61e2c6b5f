#include "app/launcher/app_module.hpp"

#include <dlfcn.h>

#include <iostream>
#include <system_error>

namespace igstudio {
namespace {

std::filesystem::path runningProgram() {
    std::error_code error;
    std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", error);
    return error ? std::filesystem::path() : program;
}

std::filesystem::path installedModule(const std::filesystem::path& program) {
    return program.parent_path() / ".." / "lib" / "igstudio" / kAppModuleName;
}

}  // namespace

std::filesystem::path findAppModule(const std::filesystem::path& program) {
    const std::filesystem::path besideProgram = program.parent_path() / kAppModuleName;
    std::error_code error;
    if (std::filesystem::exists(besideProgram, error)) {
        return besideProgram;
    }
    return installedModule(program).lexically_normal();
}

int runAppModule(int argc, char** argv) {
    const std::filesystem::path program = runningProgram();
    const std::filesystem::path module = findAppModule(program);
    // RTLD_NOW: a missing symbol is reported here, not as a crash halfway through a command.
    void* handle = dlopen(module.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
        std::cerr << "igstudio: cannot load its viewer and rendering module " << module << ": "
                  << dlerror() << "\n(the module is installed with igstudio, next to it or in "
                  << installedModule(program).parent_path().lexically_normal() << ")\n";
        return 2;
    }
    using Entry = int (*)(int, char**);
    const auto entry = reinterpret_cast<Entry>(dlsym(handle, kAppModuleEntry));
    if (entry == nullptr) {
        std::cerr << "igstudio: " << module << " is not igstudio's module: " << dlerror() << "\n";
        return 2;
    }
    // Never unloaded: Qt and the GL driver keep state and threads until the process exits.
    return entry(argc, argv);
}

}  // namespace igstudio
