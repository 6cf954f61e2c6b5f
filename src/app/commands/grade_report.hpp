#pragma once

#include <string>
#include <vector>

#include "app/commands/grade_submissions.hpp"

namespace igstudio {

struct GradedSubmission {
    Submission submission;
    Grade grade;
};

// The submission's line on stdout: "NAME: pass", "NAME: fail in state S: MISTAKE" or
// "NAME: not graded: WHY".
[[nodiscard]] std::string gradeLine(const GradedSubmission& graded);

// The HTML report: a row per submission, and for each that fails its state's three pictures
// (yours, the reference, the difference) inside the file as data: URIs, so that it opens with
// no server and no network. Everything a submission brings (its name, the driver's messages)
// is escaped; the page has no script.
[[nodiscard]] std::string htmlReport(const std::vector<GradedSubmission>& class_);

// The CSV for a gradebook: submission,result,state,mistake, a row each (RFC 4180 quoting; a
// field that a spreadsheet would run as a formula starts with ').
[[nodiscard]] std::string csvGrades(const std::vector<GradedSubmission>& class_);

}  // namespace igstudio
