#include <string>
#include <vector>

#include "app/launcher/info_command.hpp"

int main(int argc, char** argv) {
    return igstudio::runInfoCommand(std::vector<std::string>(argv + 1, argv + argc));
}
