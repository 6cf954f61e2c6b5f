#include "app/commands/grade_command.hpp"

#include <stdlib.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <optional>
#include <thread>

#include "app/commands/command_failure.hpp"
#include "app/commands/grade_report.hpp"
#include "app/commands/state_options.hpp"
#include "app/commands/usage_error.hpp"
#include "core/atomic_file.hpp"

namespace fs = std::filesystem;

namespace igstudio {

namespace {

constexpr const char* kGradeUsage =
    "usage: igstudio grade DIR [-o report.html] [--csv grades.csv]\n"
    "Grades every submission in DIR (a .frag, or a folder with one .frag and an optional\n"
    ".vert) with compare's default battery: one line each on stdout (pass, or the first\n"
    "failing state and the mistake named, or why it could not be graded). Each submission\n"
    "is drawn in a process of its own, stopped after 120 s.\n"
    "  -o report.html      an HTML report: a row each, with the failing state's pictures\n"
    "                      (yours, the reference, the difference); no server needed\n"
    "  --csv grades.csv    a CSV for a gradebook: submission,result,state,mistake\n"
    "Exit status 0 when every submission was graded (passes or fails), 1 when some could\n"
    "not be (its line says why) or DIR or an output cannot be used.\n";

// Two: this machine's cores; each compare draws on one.
constexpr unsigned kWorkers = 2;

struct GradeOptions {
    std::string folder;
    std::optional<std::string> report;
    std::optional<std::string> csv;
    bool help = false;
};

GradeOptions parseGradeOptions(const std::vector<std::string>& args) {
    GradeOptions options;
    bool folderGiven = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
        if (args[i] == "--help" || args[i] == "-h") {
            options.help = true;
        } else if (args[i] == "-o" || args[i] == "--output") {
            options.report = optionValue(args, i);
        } else if (args[i] == "--csv") {
            options.csv = optionValue(args, i);
        } else if (args[i].starts_with("-") || folderGiven) {
            throw UsageError("unknown option '" + args[i] + "'");
        } else {
            options.folder = args[i];
            folderGiven = true;
        }
    }
    if (!options.help && !folderGiven) {
        throw UsageError("grade needs DIR, the folder of submissions");
    }
    return options;
}

// A scratch folder for the pictures, removed with it.
class ScratchFolder {
  public:
    ScratchFolder() {
        std::string name = (fs::temp_directory_path() / "igstudio-grade-XXXXXX").string();
        if (mkdtemp(name.data()) == nullptr) {
            throw std::runtime_error("grade: cannot make a scratch folder in " +
                                     fs::temp_directory_path().string());
        }
        path_ = name;
    }
    ~ScratchFolder() {
        std::error_code error;
        fs::remove_all(path_, error);
    }
    ScratchFolder(const ScratchFolder&) = delete;
    ScratchFolder& operator=(const ScratchFolder&) = delete;
    [[nodiscard]] const std::string& path() const { return path_; }

  private:
    std::string path_;
};

// Grades the submissions two at a time, printing each one's line as soon as the lines before
// it are printed, so that the lines come in the folder's order while the class is graded.
std::vector<GradedSubmission> gradeAll(const std::vector<Submission>& submissions,
                                       const std::string& scratch) {
    const std::string program = fs::read_symlink("/proc/self/exe").string();
    std::vector<GradedSubmission> graded(submissions.size());
    std::vector<bool> done(submissions.size(), false);
    std::size_t printed = 0;
    std::mutex printing;
    std::atomic<std::size_t> next = 0;
    const auto work = [&] {
        for (std::size_t i = next++; i < submissions.size(); i = next++) {
            GradedSubmission row{submissions[i], {}};
            try {
                row.grade = gradeSubmission(submissions[i], program, scratch, std::to_string(i));
            } catch (const std::exception& error) {
                // One submission's trouble (its scratch file) is its row's, not the class's.
                row.grade.mistake = error.what();
            }
            const std::lock_guard lock(printing);
            graded[i] = std::move(row);
            done[i] = true;
            for (; printed < done.size() && done[printed]; ++printed) {
                std::printf("%s\n", gradeLine(graded[printed]).c_str());
            }
            std::fflush(stdout);
        }
    };
    std::vector<std::jthread> workers;
    for (unsigned w = 0; w < kWorkers; ++w) {
        workers.emplace_back(work);
    }
    workers.clear();
    return graded;
}

}  // namespace

int runGradeCommand(const std::vector<std::string>& args) {
    GradeOptions options;
    try {
        options = parseGradeOptions(args);
        if (options.help) {
            std::cout << kGradeUsage;
            return 0;
        }
    } catch (const UsageError& error) {
        std::cerr << "igstudio: " << error.what() << "\n" << kGradeUsage;
        return 2;
    }
    return exitStatusOf([&] {
        const std::vector<Submission> submissions = findSubmissions(options.folder);
        const ScratchFolder scratch;
        const std::vector<GradedSubmission> graded = gradeAll(submissions, scratch.path());
        std::size_t passed = 0;
        std::size_t notGraded = 0;
        for (const GradedSubmission& submission : graded) {
            passed += submission.grade.verdict == Grade::Verdict::Pass ? 1U : 0U;
            notGraded += submission.grade.verdict == Grade::Verdict::NotGraded ? 1U : 0U;
        }
        std::printf("grade: %zu submissions, %zu pass, %zu fail, %zu not graded\n", graded.size(),
                    passed, graded.size() - passed - notGraded, notGraded);
        std::fflush(stdout);
        if (options.report) {
            writeFileAtomically(*options.report, htmlReport(graded));
        }
        if (options.csv) {
            writeFileAtomically(*options.csv, csvGrades(graded));
        }
        return notGraded == 0 ? 0 : 1;
    });
}

}  // namespace igstudio
