#include "app/commands/grade_report.hpp"

#include <algorithm>
#include <array>

#include "core/markup_escape.hpp"

namespace igstudio {

namespace {

std::string verdictName(Grade::Verdict verdict) {
    switch (verdict) {
        case Grade::Verdict::Pass:
            return "pass";
        case Grade::Verdict::Fail:
            return "fail";
        case Grade::Verdict::NotGraded:
            break;
    }
    return "not graded";
}

std::string base64(const std::string& bytes) {
    constexpr const char* kDigits =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string text;
    text.reserve((bytes.size() + 2) / 3 * 4);
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::size_t left = bytes.size() - i;
        unsigned group = static_cast<unsigned char>(bytes[i]) << 16U;
        if (left > 1) {
            group |= static_cast<unsigned char>(bytes[i + 1]) << 8U;
        }
        if (left > 2) {
            group |= static_cast<unsigned char>(bytes[i + 2]);
        }
        text += kDigits[(group >> 18U) & 63U];
        text += kDigits[(group >> 12U) & 63U];
        text += left > 1 ? kDigits[(group >> 6U) & 63U] : '=';
        text += left > 2 ? kDigits[group & 63U] : '=';
    }
    return text;
}

std::string csvField(const std::string& text) {
    // A leading =, +, - or @ makes a spreadsheet run the field as a formula.
    const bool formula =
        !text.empty() && std::string("=+-@").find(text.front()) != std::string::npos;
    std::string field = "\"" + std::string(formula ? "'" : "");
    for (const char c : text) {
        field += c == '"' ? std::string("\"\"") : std::string(1, c);
    }
    return field + "\"";
}

constexpr const char* kStyle =
    "body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}"
    "td,th{border:1px solid #ccc;padding:.4em;vertical-align:top;text-align:left}"
    ".pass{color:#080}.fail{color:#b00}.not-graded{color:#a60}"
    "pre{white-space:pre-wrap;max-width:60em;margin:0}img{image-rendering:pixelated;width:240px}"
    "figure{margin:.2em}.pictures{display:flex}";

}  // namespace

std::string gradeLine(const GradedSubmission& graded) {
    const Grade& grade = graded.grade;
    std::string line = graded.submission.name + ": " + verdictName(grade.verdict);
    if (grade.verdict == Grade::Verdict::Fail) {
        line += " in state " + grade.state + ": " + grade.mistake;
    } else if (grade.verdict == Grade::Verdict::NotGraded) {
        line += ": " + grade.mistake;
    }
    return line;
}

std::string htmlReport(const std::vector<GradedSubmission>& class_) {
    std::string html =
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\">"
        "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; "
        "img-src data:; style-src 'unsafe-inline'\">"
        "<title>igstudio grades</title><style>";
    html += kStyle;
    html +=
        "</style></head><body>\n<h1>igstudio grades</h1>\n<table>\n"
        "<tr><th>submission</th><th>result</th><th>state</th><th>mistake</th></tr>\n";
    for (const GradedSubmission& graded : class_) {
        const Grade& grade = graded.grade;
        const std::string verdict = verdictName(grade.verdict);
        std::string className = verdict;
        std::replace(className.begin(), className.end(), ' ', '-');
        html += "<tr><td>" + escapeMarkup(graded.submission.name) + "</td><td class=\"" +
                className + "\">" + verdict + "</td><td>" + escapeMarkup(grade.state) +
                "</td><td><pre>" + escapeMarkup(grade.mistake);
        if (!grade.details.empty()) {
            html += "\n" + escapeMarkup(grade.details);
        }
        html += "</pre>";
        html += "<div class=\"pictures\">";
        constexpr std::array kCaptions = {"yours", "the reference", "the difference"};
        for (std::size_t i = 0; i < grade.pictures.size() && i < kCaptions.size(); ++i) {
            const std::string png = contentsOf(grade.pictures[i]);
            if (!png.empty()) {
                html += "<figure><img alt=\"" + std::string(kCaptions[i]) +
                        "\" src=\"data:image/png;base64," + base64(png) + "\"><figcaption>" +
                        kCaptions[i] + "</figcaption></figure>";
            }
        }
        html += "</div></td></tr>\n";
    }
    html += "</table>\n</body></html>\n";
    return html;
}

std::string csvGrades(const std::vector<GradedSubmission>& class_) {
    std::string csv = "submission,result,state,mistake\r\n";
    for (const GradedSubmission& graded : class_) {
        csv += csvField(graded.submission.name) + "," +
               csvField(verdictName(graded.grade.verdict)) + "," + csvField(graded.grade.state) +
               "," + csvField(graded.grade.mistake) + "\r\n";
    }
    return csv;
}

}  // namespace igstudio
