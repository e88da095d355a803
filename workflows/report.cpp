#include "workflows/report.hpp"

#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "core/atomic_file.hpp"
#include "core/csv.hpp"
#include "core/manifest.hpp"

namespace mlf {

std::string base64_encode(const std::string& bytes) {
    static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    std::size_t i = 0;
    for (; i + 2 < bytes.size(); i += 3) {
        const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
                           (static_cast<unsigned char>(bytes[i + 1]) << 8) | static_cast<unsigned char>(bytes[i + 2]);
        out += table[(v >> 18) & 63];
        out += table[(v >> 12) & 63];
        out += table[(v >> 6) & 63];
        out += table[v & 63];
    }
    if (i < bytes.size()) {
        unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
        if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
        out += table[(v >> 18) & 63];
        out += table[(v >> 12) & 63];
        out += i + 1 < bytes.size() ? table[(v >> 6) & 63] : '=';
        out += '=';
    }
    return out;
}

std::string html_escape(const std::string& text) {
    std::string out;
    for (char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default: out += c;
        }
    }
    return out;
}

namespace {
std::string read_bytes(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::string csv_as_html(const std::filesystem::path& file) {
    const CsvTable t = read_csv(file);
    std::string html = "<table><tr>";
    for (const auto& c : t.columns) html += "<th>" + html_escape(c) + "</th>";
    html += "</tr>\n";
    const std::size_t shown = std::min<std::size_t>(t.rows.size(), 40);
    for (std::size_t r = 0; r < shown; ++r) {
        html += "<tr>";
        for (const auto& cell : t.rows[r]) html += "<td>" + html_escape(cell) + "</td>";
        html += "</tr>\n";
    }
    html += "</table>\n";
    if (shown < t.rows.size()) html += fmt::format("<p class=note>{} of {} rows shown.</p>\n", shown, t.rows.size());
    return html;
}
}  // namespace

std::vector<std::filesystem::path> Report::files_shown() const {
    std::vector<std::filesystem::path> files;
    for (const auto& s : sections_) {
        files.insert(files.end(), s.images.begin(), s.images.end());
        files.insert(files.end(), s.csv_tables.begin(), s.csv_tables.end());
    }
    return files;
}

void Report::write(const std::filesystem::path& file, const std::filesystem::path& base) const {
    std::string html = fmt::format(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{0}</title>\n<style>"
        "body{{font-family:sans-serif;max-width:1100px;margin:auto;padding:1em;color:#222}}"
        "img{{max-width:100%;border:1px solid #ddd;margin:0.5em 0}}table{{border-collapse:collapse;font-size:0.85em}}"
        "td,th{{border:1px solid #ccc;padding:2px 6px;text-align:right}}.file{{color:#666;font-size:0.8em}}"
        ".note{{color:#666;font-size:0.85em}}</style></head><body>\n<h1>{0}</h1>\n"
        "<p class=note>mlf {1} ({2})</p>\n",
        html_escape(title_), program_version(), git_revision());
    for (const auto& s : sections_) {
        html += "<h2>" + html_escape(s.title) + "</h2>\n";
        if (!s.text.empty()) {
            std::istringstream paragraphs(s.text);
            std::string p;
            while (std::getline(paragraphs, p))
                if (!p.empty()) html += "<p>" + html_escape(p) + "</p>\n";
        }
        for (std::size_t k = 0; k < s.images.size(); ++k) {
            const auto& img = s.images[k];
            const auto rel = std::filesystem::relative(img, base).string();
            const std::string caption = k < s.captions.size() && !s.captions[k].empty() ? html_escape(s.captions[k]) + " " : "";
            html += fmt::format("<figure><img alt=\"{0}\" src=\"data:image/png;base64,{1}\"><figcaption>{2}<span class=file>{0}"
                                "</span></figcaption></figure>\n",
                                html_escape(rel), base64_encode(read_bytes(img)), caption);
        }
        for (const auto& csv : s.csv_tables) {
            html += "<p class=file>" + html_escape(std::filesystem::relative(csv, base).string()) + "</p>\n";
            html += csv_as_html(csv);
        }
    }
    html += "</body></html>\n";
    write_file_atomic(file, html);
}

}  // namespace mlf
