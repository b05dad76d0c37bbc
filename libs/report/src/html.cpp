#include "tf/report/html.hpp"

#include <sstream>

namespace tf::report {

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

std::string index_html(const ReportPage& page, const ReportPlan& plan) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << html_escape(page.title)
    << "</title>\n<style>\n"
       "body { font-family: sans-serif; max-width: 1100px; margin: 1em auto; padding: 0 1em; }\n"
       "pre { background: #f4f4f4; padding: 0.6em; overflow-x: auto; font-size: 0.85em; }\n"
       "figure { margin: 1.5em 0; } figure img { max-width: 100%; border: 1px solid #ddd; }\n"
       "figcaption { font-size: 0.9em; color: #333; } .skipped { color: #8a5a00; }\n"
       "</style>\n</head>\n<body>\n";
  h << "<h1>" << html_escape(page.title) << "</h1>\n<p>Log: <code>" << html_escape(page.source_file)
    << "</code></p>\n";
  h << "<h2>Tracking metrics</h2>\n<pre id=\"metrics\">" << html_escape(page.metrics_table) << "</pre>\n";
  if (!page.notes.empty()) {
    h << "<ul>\n";
    for (const auto& n : page.notes) h << "<li>" << html_escape(n) << "</li>\n";
    h << "</ul>\n";
  }
  h << "<h2>Figures</h2>\n";
  for (const auto& f : plan.figures) {
    h << "<figure>\n<img src=\"" << html_escape(f.png) << "\" alt=\"" << html_escape(f.figure.title) << "\">\n"
      << "<figcaption>" << html_escape(f.caption) << "</figcaption>\n</figure>\n";
  }
  if (!plan.skipped.empty()) {
    h << "<h2>Not plotted</h2>\n<ul class=\"skipped\">\n";
    for (const auto& s : plan.skipped)
      h << "<li><b>" << html_escape(s.name) << "</b>: " << html_escape(s.reason) << "</li>\n";
    h << "</ul>\n";
  }
  h << "<h2>Data</h2>\n<p>";
  for (std::size_t i = 0; i < plan.tables.size(); ++i)
    h << (i ? " &middot; " : "") << "<a href=\"" << html_escape(plan.tables[i]) << "\">" << html_escape(plan.tables[i])
      << "</a>";
  h << " &middot; <a href=\"summary.json\">summary.json</a></p>\n";
  // Every image loaded with a real size? (read by tests/report through chromium --dump-dom)
  h << "<p id=\"image-check\">images: checking</p>\n"
       "<script>\n"
       "window.addEventListener('load', function () {\n"
       "  var images = Array.prototype.slice.call(document.images);\n"
       "  var bad = images.filter(function (i) { return !(i.complete && i.naturalWidth > 0 && i.naturalHeight > 0); });\n"
       "  document.getElementById('image-check').textContent = bad.length === 0\n"
       "    ? 'images: ' + images.length + ' loaded'\n"
       "    : 'images: FAILED ' + bad.map(function (i) { return i.getAttribute('src'); }).join(' ');\n"
       "});\n"
       "</script>\n</body>\n</html>\n";
  return h.str();
}

}  // namespace tf::report
