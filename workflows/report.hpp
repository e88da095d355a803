#pragma once
// report.html: one self-contained page (charts embedded as base64 PNG, tables inline) that shows
// a run's results. Built from sections; every file it shows is listed, so a test can check that
// the report names every file it embeds.
#include <filesystem>
#include <string>
#include <vector>

namespace mlf {

struct ReportSection {
    std::string title;
    std::string text;                                  // plain text paragraphs (escaped)
    std::vector<std::filesystem::path> images;         // PNG files, embedded
    std::vector<std::filesystem::path> csv_tables;     // shown as HTML tables (first 40 rows)
    std::vector<std::string> captions = {};            // per image: what to read from it (may be shorter)
};

class Report {
public:
    explicit Report(std::string title) : title_(std::move(title)) {}
    void add(ReportSection section) { sections_.push_back(std::move(section)); }
    // Writes the page atomically; `base` is the folder the shown file names are relative to.
    void write(const std::filesystem::path& file, const std::filesystem::path& base) const;
    std::vector<std::filesystem::path> files_shown() const;

private:
    std::string title_;
    std::vector<ReportSection> sections_;
};

std::string base64_encode(const std::string& bytes);
std::string html_escape(const std::string& text);

}  // namespace mlf
