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

namespace {

void page_head(std::ostringstream& h, const std::string& title, const std::string& source_file) {
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << html_escape(title)
    << "</title>\n<style>\n"
       "body { font-family: sans-serif; max-width: 1100px; margin: 1em auto; padding: 0 1em; }\n"
       "pre { background: #f4f4f4; padding: 0.6em; overflow-x: auto; font-size: 0.85em; }\n"
       "figure { margin: 1.5em 0; } figure img { max-width: 100%; border: 1px solid #ddd; }\n"
       "figcaption { font-size: 0.9em; color: #333; } .skipped { color: #8a5a00; }\n"
       "</style>\n</head>\n<body>\n";
  h << "<h1>" << html_escape(title) << "</h1>\n<p>Log: <code>" << html_escape(source_file) << "</code></p>\n";
}

void notes_list(std::ostringstream& h, const std::vector<std::string>& notes) {
  if (notes.empty()) return;
  h << "<ul>\n";
  for (const auto& n : notes) h << "<li>" << html_escape(n) << "</li>\n";
  h << "</ul>\n";
}

void figures_section(std::ostringstream& h, const ReportPlan& plan) {
  for (const auto& f : plan.figures) {
    h << "<figure>\n<img src=\"" << html_escape(f.png) << "\" alt=\"" << html_escape(f.figure.title) << "\">\n"
      << "<figcaption>" << html_escape(f.caption) << "</figcaption>\n</figure>\n";
  }
}

void data_links(std::ostringstream& h, const ReportPlan& plan) {
  h << "<h2>Data</h2>\n<p>";
  for (std::size_t i = 0; i < plan.tables.size(); ++i)
    h << (i ? " &middot; " : "") << "<a href=\"" << html_escape(plan.tables[i]) << "\">" << html_escape(plan.tables[i])
      << "</a>";
  h << " &middot; <a href=\"summary.json\">summary.json</a></p>\n";
}

// Every image loaded with a real size? (read by tests/report through chromium --dump-dom)
void image_check_and_end(std::ostringstream& h) {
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
}

}  // namespace

std::string index_html(const ReportPage& page, const ReportPlan& plan) {
  std::ostringstream h;
  page_head(h, page.title, page.source_file);
  h << "<h2>Tracking metrics</h2>\n<pre id=\"metrics\">" << html_escape(page.metrics_table) << "</pre>\n";
  notes_list(h, page.notes);
  h << "<h2>Figures</h2>\n";
  figures_section(h, plan);
  if (!plan.skipped.empty()) {
    h << "<h2>Not plotted</h2>\n<ul class=\"skipped\">\n";
    for (const auto& s : plan.skipped)
      h << "<li><b>" << html_escape(s.name) << "</b>: " << html_escape(s.reason) << "</li>\n";
    h << "</ul>\n";
  }
  data_links(h, plan);
  image_check_and_end(h);
  return h.str();
}

std::string fleet_index_html(const FleetPage& page, const ReportPlan& plan) {
  std::ostringstream h;
  page_head(h, page.title, page.source_file);
  h << "<h2>Tracking errors per vehicle</h2>\n<pre id=\"vehicle-errors\">" << html_escape(page.errors_table)
    << "</pre>\n<pre id=\"fleet-metrics\">" << html_escape(page.fleet_metrics) << "</pre>\n";
  notes_list(h, page.notes);
  h << "<h2>Vehicles</h2>\n<ul id=\"vehicles\">\n";
  for (const auto& v : page.vehicles)
    h << "<li><a href=\"" << html_escape(v.href) << "\">" << html_escape(v.text) << "</a></li>\n";
  h << "</ul>\n<h2>Top view</h2>\n";
  figures_section(h, plan);
  data_links(h, plan);
  image_check_and_end(h);
  return h.str();
}

}  // namespace tf::report
