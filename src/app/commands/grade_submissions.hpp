#pragma once

#include <optional>
#include <string>
#include <vector>

namespace igstudio {

// One student's work in the folder `grade` is given: a .frag, or a folder with one .frag and at
// most one .vert.
struct Submission {
    std::string name;  // the file's or folder's name in the folder
    std::optional<std::string> fragmentShader;
    std::optional<std::string> vertexShader;
    std::string problem;  // why it cannot be graded (a folder without a .frag); empty if none
};

// The submissions in `folder`, by name. Other files are not submissions. Throws
// std::runtime_error when the folder cannot be read.
[[nodiscard]] std::vector<Submission> findSubmissions(const std::string& folder);

// How a submission fared.
struct Grade {
    enum class Verdict { Pass, Fail, NotGraded };
    Verdict verdict = Verdict::NotGraded;
    std::string state;    // the first failing state's line
    std::string mistake;  // the mistake compare named, or why it could not be graded
    std::string details;  // the rest: the worst pixel's terms, the driver's messages
    // The first failing state's pictures (yours, the reference, the difference), when written.
    std::vector<std::string> pictures;
};

// The bytes of `file`; empty when it cannot be read.
[[nodiscard]] std::string contentsOf(const std::string& file);

// The time a submission's compare may take before it is stopped.
inline constexpr int kGradeTimeLimitSeconds = 120;

// Grades `submission` with `igstudio compare` (its default battery, at a small size) run as a
// child process of `program` (this igstudio), so that a shader that crashes the driver or
// never ends takes only its own row with it; its pictures go into `scratch` as `stem`-*.png.
[[nodiscard]] Grade gradeSubmission(const Submission& submission, const std::string& program,
                                    const std::string& scratch, const std::string& stem);

}  // namespace igstudio
