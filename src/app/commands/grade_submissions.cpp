#include "app/commands/grade_submissions.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "app/io/child_process.hpp"

namespace fs = std::filesystem;

namespace igstudio {

namespace {

// The frame size of a grade's battery: small, so that a class is graded in minutes; every
// state still shows each term over many pixels.
constexpr const char* kGradeSize = "160x120";
// The exit status `timeout` gives when it stopped the command.
constexpr int kTimedOut = 124;
constexpr int kSignalledBase = 128;

// The files in `folder` whose name ends with `suffix`, by name.
std::vector<fs::path> filesEndingWith(const fs::path& folder, const std::string& suffix) {
    std::vector<fs::path> files;
    std::error_code error;
    for (const fs::directory_entry& entry : fs::directory_iterator(folder, error)) {
        if (entry.is_regular_file(error) && entry.path().filename().string().ends_with(suffix)) {
            files.push_back(entry.path());
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

Submission folderSubmission(const fs::path& folder) {
    Submission submission{folder.filename().string(), std::nullopt, std::nullopt, ""};
    const std::vector<fs::path> fragments = filesEndingWith(folder, ".frag");
    const std::vector<fs::path> vertices = filesEndingWith(folder, ".vert");
    if (fragments.size() != 1) {
        submission.problem = fragments.empty() ? "the folder holds no .frag"
                                               : "the folder holds more than one .frag";
    } else if (vertices.size() > 1) {
        submission.problem = "the folder holds more than one .vert";
    } else {
        submission.fragmentShader = fragments.front().string();
        if (!vertices.empty()) {
            submission.vertexShader = vertices.front().string();
        }
    }
    return submission;
}

// The rest of the line of `text` that starts with `prefix`; none without one.
std::optional<std::string> lineAfter(const std::string& text, const std::string& prefix) {
    const std::size_t at = text.starts_with(prefix) ? 0 : text.find("\n" + prefix);
    if (at == std::string::npos) {
        return std::nullopt;
    }
    const std::size_t from = at + (at == 0 ? 0 : 1) + prefix.size();
    return text.substr(from, text.find('\n', from) - from);
}

// A failing compare's report: the state, the mistake and what follows it.
Grade failureOf(const std::string& out) {
    Grade grade;
    grade.verdict = Grade::Verdict::Fail;
    grade.state = lineAfter(out, "first failing state: ").value_or("");
    grade.mistake = lineAfter(out, "mistake: ").value_or("");
    if (const std::optional<std::string> inspected = lineAfter(out, "inspect: ")) {
        grade.details = "inspect: " + *inspected;
    }
    return grade;
}

// Why compare could not grade the shader: its messages, "igstudio: " taken off.
Grade notGraded(const std::string& err) {
    Grade grade;
    std::string text = err;
    if (text.starts_with("igstudio: ")) {
        text.erase(0, std::string("igstudio: ").size());
    }
    std::size_t end = text.find('\n');
    // "shader F does not compile (...):" says what the next line, the driver's first message,
    // is about: the two make the reason.
    if (end != std::string::npos && end > 0 && text[end - 1] == ':') {
        text[end] = ' ';
        end = text.find('\n', end);
    }
    grade.mistake = text.substr(0, end);
    grade.details = end == std::string::npos ? "" : text.substr(end + 1);
    if (grade.mistake.empty()) {
        grade.mistake = "compare ended without a word";
    }
    return grade;
}

}  // namespace

std::string contentsOf(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

std::vector<Submission> findSubmissions(const std::string& folder) {
    std::error_code error;
    fs::directory_iterator entries(folder, error);
    if (error) {
        throw std::runtime_error("grade: cannot read the folder '" + folder +
                                 "': " + error.message());
    }
    std::vector<Submission> submissions;
    for (const fs::directory_entry& entry : entries) {
        const std::string name = entry.path().filename().string();
        if (entry.is_directory(error)) {
            submissions.push_back(folderSubmission(entry.path()));
        } else if (name.ends_with(".frag") && entry.is_regular_file(error)) {
            submissions.push_back({name, entry.path().string(), std::nullopt, ""});
        }
    }
    std::sort(submissions.begin(), submissions.end(),
              [](const Submission& a, const Submission& b) { return a.name < b.name; });
    return submissions;
}

Grade gradeSubmission(const Submission& submission, const std::string& program,
                      const std::string& scratch, const std::string& stem) {
    if (!submission.fragmentShader) {
        Grade grade;
        grade.mistake = submission.problem;
        return grade;
    }
    const std::string picture = (fs::path(scratch) / stem).string();
    std::vector<std::string> argv = {"timeout",
                                     "--kill-after=5",
                                     std::to_string(kGradeTimeLimitSeconds),
                                     program,
                                     "compare",
                                     "--shader",
                                     *submission.fragmentShader,
                                     "--size",
                                     kGradeSize,
                                     "--pictures",
                                     picture};
    if (submission.vertexShader) {
        argv.insert(argv.end(), {"--vertex-shader", *submission.vertexShader});
    }
    const std::string errFile = picture + "-stderr.txt";
    const int errFd = ::open(errFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
    if (errFd < 0) {
        throw std::system_error(errno, std::generic_category(), "grade: " + errFile);
    }
    std::string out;
    int status = -1;
    try {
        ChildProcess child(argv, true, errFd);
        out = child.readOutput();
        status = child.wait();
    } catch (const std::system_error& error) {
        ::close(errFd);
        Grade grade;
        grade.mistake = std::string("cannot run compare: ") + error.what();
        return grade;
    }
    ::close(errFd);
    const std::string err = contentsOf(errFile);
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    Grade grade;
    if (code == 0 && out.find("\nresult: pass\n") != std::string::npos) {
        grade.verdict = Grade::Verdict::Pass;
    } else if (code == 1 && out.find("\nresult: fail\n") != std::string::npos) {
        grade = failureOf(out);
        grade.pictures = {picture + "-yours.png", picture + "-reference.png",
                          picture + "-difference.png"};
    } else if (code == kTimedOut) {
        grade.mistake = "compare took more than " + std::to_string(kGradeTimeLimitSeconds) +
                        " s and was stopped";
    } else if (code == -1 || code > kSignalledBase) {
        // `timeout` gives 128 + the signal that ended the command.
        grade.mistake = "compare was killed by signal " +
                        std::to_string(code == -1 ? WTERMSIG(status) : code - kSignalledBase);
        grade.details = err;
    } else {
        grade = notGraded(err);
    }
    return grade;
}

}  // namespace igstudio
