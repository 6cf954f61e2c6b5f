#include "app/model_loading.hpp"

#include "core/load_error.hpp"

namespace igstudio {

LoadedModel loadModel(const std::string& file) {
    throw LoadError(file + ": PLY loading is not available in this build yet");
}

LoadedModel loadProfile(const std::string& file, const std::string& /*axis*/, int /*sides*/) {
    throw LoadError(file + ": profiles are not available in this build yet");
}

}  // namespace igstudio
