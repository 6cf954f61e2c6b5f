#pragma once

#include <string>
#include <vector>

namespace igstudio {

// `igstudio grade DIR [-o report.html] [--csv grades.csv]`: every submission in DIR compared
// with the built-in lighting (compare's default battery), a line each on stdout, an HTML
// report and a CSV. Exit status 0 when every submission was graded (pass or fail), 1 when one
// could not be (it does not compile, is not text...: its line says why, and grading goes on) or
// the folder or an output cannot be used, 2 on a usage error.
int runGradeCommand(const std::vector<std::string>& args);

}  // namespace igstudio
