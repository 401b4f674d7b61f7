// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/report/page.hpp"

#include <fmt/format.h>

#include "railnoise/report/vendored_js.hpp"

namespace railnoise::report {
namespace {

constexpr std::string_view kStyle = R"CSS(
body{font-family:sans-serif;margin:0 auto;max-width:1100px;padding:0 1.5em 3em;color:#222;line-height:1.4}
header{border-bottom:2px solid #4c78a8;margin-bottom:1em}
h1{font-size:1.6em;margin:.6em 0 .1em}h2{font-size:1.3em;margin-top:1.6em;border-bottom:1px solid #ccc}
h3{font-size:1.05em;margin:1.2em 0 .3em}
.subtitle{color:#555;margin:0 0 .6em}.caption{color:#555;font-size:.85em;margin:.2em 0 .4em;white-space:pre-line}
table{border-collapse:collapse;font-size:.9em;margin:.5em 0}td,th{border:1px solid #ccc;padding:.2em .5em;text-align:left}
th{background:#f0f4f8}td.num{text-align:right;font-variant-numeric:tabular-nums}
.warnings{background:#fff6e0;border-left:4px solid #e0a000;padding:.4em 1em}
#report-errors{background:#fde8e8;border-left:4px solid #c00;padding:.4em 1em}
#report-errors:empty{display:none}nav ul{columns:3;font-size:.9em}
pre{background:#f6f6f6;padding:.6em;overflow:auto;font-size:.8em;max-height:30em}
.plot{min-height:50px}.vega-bindings{font-size:.85em;margin-top:.3em}.vega-bind{display:inline-block;margin-right:1.2em}
footer{margin-top:3em;color:#777;font-size:.8em}
)CSS";

// Installed before the libraries: any error or warning of the page is kept in the page itself
// (the list #report-errors), as well as on the console, so a test can read it from the DOM.
constexpr std::string_view kErrorCapture = R"JS(
window.railnoiseProblems = [];
(function () {
  function keep(kind, args) {
    var text = Array.prototype.map.call(args, function (a) { return a && a.stack ? a.stack : String(a); }).join(' ');
    window.railnoiseProblems.push(kind + ': ' + text);
  }
  var error = console.error, warn = console.warn;
  console.error = function () { keep('error', arguments); error.apply(console, arguments); };
  console.warn = function () { keep('warning', arguments); warn.apply(console, arguments); };
  window.addEventListener('error', function (e) { keep('uncaught', [e.message + ' (' + e.filename + ':' + e.lineno + ')']); });
  window.addEventListener('unhandledrejection', function (e) { keep('unhandled rejection', [e.reason]); });
})();
)JS";

// Renders every plot; marks each rendered one (data-rendered) and the page (data-report-status).
constexpr std::string_view kRender = R"JS(
(function () {
  var specs = JSON.parse(document.getElementById('railnoise-specs').textContent);
  // Inline data come as columns (report/vega.cpp); Vega-Lite takes records.
  function records(node) {
    if (!node || typeof node !== 'object') return;
    if (node.data && node.data.railnoise_columns) {
      var c = node.data.railnoise_columns, keys = Object.keys(c), n = keys.length ? c[keys[0]].length : 0, rows = [];
      for (var i = 0; i < n; ++i) { var r = {}; for (var k = 0; k < keys.length; ++k) r[keys[k]] = c[keys[k]][i]; rows.push(r); }
      node.data = {values: rows};
    }
    (node.layer || []).forEach(records);
  }
  Object.keys(specs).forEach(function (id) { records(specs[id]); });
  var plots = Array.prototype.slice.call(document.querySelectorAll('div.plot'));
  var options = {renderer: 'canvas', actions: {export: true, source: false, compiled: false, editor: false}};
  function show() {
    var list = document.getElementById('report-errors');
    window.railnoiseProblems.forEach(function (p) { var li = document.createElement('li'); li.textContent = p; list.appendChild(li); });
    document.body.setAttribute('data-report-status', 'done');
  }
  if (typeof vegaEmbed !== 'function') { console.error('the plotting library did not load'); show(); return; }
  Promise.all(plots.map(function (el) {
    var id = el.getAttribute('data-plot');
    return vegaEmbed(el, specs[id], options).then(function () { el.setAttribute('data-rendered', 'true'); })
      .catch(function (e) { console.error('plot ' + id + ': ' + e); });
  })).then(show, show);
})();
)JS";

// JSON inside <script> must not close the element: "</" becomes "<\/" (the same JSON string).
std::string script_safe_json(const nlohmann::json& j) {
  std::string s = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    out += s[i];
    if (s[i] == '<' && i + 1 < s.size() && s[i + 1] == '/') out += '\\';
  }
  return out;
}

std::string render_section(Section& s, nlohmann::json& specs) {
  std::string out = fmt::format("<section id=\"{}\">\n<h2>{}</h2>\n{}\n", escape_html(s.id), escape_html(s.title), s.html);
  for (Plot& p : s.plots) {
    out += fmt::format("<h3>{}</h3>\n<div class=\"plot\" data-plot=\"{}\"></div>\n", escape_html(p.title),
                       escape_html(p.id));
    if (!p.caption.empty()) out += fmt::format("<p class=\"caption\">{}</p>\n", escape_html(p.caption));
    specs[p.id] = std::move(p.spec);
  }
  return out + "</section>\n";
}

}  // namespace

std::string escape_html(std::string_view text) {
  std::string out;
  out.reserve(text.size());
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

std::string html_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  std::string out = "<table>\n<tr>";
  for (const auto& h : header) out += "<th>" + h + "</th>";
  out += "</tr>\n";
  for (const auto& row : rows) {
    out += "<tr>";
    for (const auto& cell : row) out += "<td>" + cell + "</td>";
    out += "</tr>\n";
  }
  return out + "</table>\n";
}

std::string render_page(Page page) {
  nlohmann::json specs = nlohmann::json::object();
  std::string body;
  std::string contents;
  for (Section& s : page.sections) {
    body += render_section(s, specs);
    contents += fmt::format("<li><a href=\"#{}\">{}</a></li>", escape_html(s.id), escape_html(s.title));
  }
  std::string warnings;
  if (!page.warnings.empty()) {
    warnings = "<div class=\"warnings\"><strong>Warnings of this run</strong><ul>";
    for (const auto& w : page.warnings) warnings += "<li>" + escape_html(w) + "</li>";
    warnings += "</ul></div>\n";
  }
  std::string files;
  for (const auto& f : page.files) files += (files.empty() ? "" : ", ") + escape_html(f);
  std::string html;
  html.reserve(vega_js().size() + vega_lite_js().size() + vega_embed_js().size() + body.size() + 200000);
  html += fmt::format("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{}</title>\n"
                      "<style>{}</style>\n<script>{}</script>\n",
                      escape_html(page.title), kStyle, kErrorCapture);
  html += "<script>";
  html += vega_js();
  html += "</script>\n<script>";
  html += vega_lite_js();
  html += "</script>\n<script>";
  html += vega_embed_js();
  html += "</script>\n</head>\n<body data-report-status=\"loading\">\n";
  html += fmt::format("<header><h1>{}</h1><p class=\"subtitle\">{}</p></header>\n<ul id=\"report-errors\"></ul>\n{}"
                      "<nav><ul>{}</ul></nav>\n",
                      escape_html(page.title), escape_html(page.subtitle), warnings, contents);
  html += body;
  html += fmt::format("<footer>Files of this folder: {}.<br>Written by railnoise {}; plots by {} (BSD-3-Clause), "
                      "embedded in this file. Drag to pan, scroll to zoom, double-click to reset; the ⋯ menu saves "
                      "a plot as PNG or SVG.</footer>\n",
                      files, RAILNOISE_VERSION, vendored_versions());
  html += "<script type=\"application/json\" id=\"railnoise-specs\">" + script_safe_json(specs) + "</script>\n";
  html += fmt::format("<script>{}</script>\n</body>\n</html>\n", kRender);
  return html;
}

}  // namespace railnoise::report
