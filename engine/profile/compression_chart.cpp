#include "profile/compression_chart.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

#include "core/error.h"
#include "profile/child_process.h"
#include "profile/gnuplot.h"

namespace specula::profile {

namespace {

constexpr size_t kMaxFormats = 4;  // the 2x2 grid
constexpr int kWidth = 1200, kHeight = 900;

std::vector<std::string> formats_of(const std::vector<CompressionPoint>& points) {
  std::vector<std::string> out;
  for (const auto& p : points)
    if (std::find(out.begin(), out.end(), p.format) == out.end()) out.push_back(p.format);
  return out;
}

}  // namespace

void plot_compression(const std::filesystem::path& output, const std::vector<CompressionPoint>& points,
                      const std::string& title) {
  const std::string where = output.string();
  const std::string term = gnuplot_terminal(output, kWidth, kHeight);
  if (points.empty()) throw InputError(where, "no results to chart");
  for (const auto& p : points)
    if (!std::isfinite(p.psnr_db) || !std::isfinite(p.mpix_s) || p.psnr_db <= 0 || p.mpix_s <= 0)
      throw InputError(where, fmt::format("{} {} {} has a non-finite or non-positive PSNR or speed", p.format, p.encoder, p.quality));
  const std::vector<std::string> formats = formats_of(points);
  if (formats.size() > kMaxFormats) throw InputError(where, fmt::format("more than {} formats to chart", kMaxFormats));
  std::map<std::string, int> colours;  // one gnuplot colour index per encoder, in order of appearance
  for (const auto& p : points) colours.emplace(p.encoder, int(colours.size()) + 1);

  TempDir dir("specula-chart-");
  const auto file = [&](const std::string& name) { return gnuplot_quote((dir.path() / name).string()); };
  const std::filesystem::path chart = dir.path() / ("chart" + output.extension().string());
  std::string s = fmt::format("set terminal {}\nset output {}\n", term, gnuplot_quote(chart.string()));
  s += fmt::format("set multiplot layout 2,2 title {}\n", gnuplot_quote(title));
  s += "set logscale x\nset grid\nset key below horizontal font ',8'\n";
  s += "set xlabel 'encode speed, Mpix/s on one thread'\nset ylabel 'pooled PSNR (dB)'\n";
  for (size_t f = 0; f < formats.size(); ++f) {
    std::vector<std::string> plots;
    double bits = 0;
    for (const auto& [encoder, colour] : colours) {
      std::string data;
      for (const auto& p : points)
        if (p.format == formats[f] && p.encoder == encoder) {
          // A data file's columns split at blanks: the label keeps one word.
          std::string label = p.quality;
          std::replace_if(label.begin(), label.end(), [](unsigned char c) { return std::isspace(c) || c == '"'; }, '_');
          data += fmt::format("{} {} {}\n", p.mpix_s, p.psnr_db, label);
          bits = p.bits_per_texel;
        }
      if (data.empty()) continue;
      const std::string name = fmt::format("f{}_{}.dat", f, colour);
      write_chart_file(dir.path() / name, data, output);
      plots.push_back(fmt::format("{} using 1:2 with points pt 7 ps 1.3 lc {} title {}", file(name), colour, gnuplot_quote(encoder)));
      plots.push_back(fmt::format("{} using 1:2:3 with labels offset char 0,0.8 font ',7' tc lt {} notitle", file(name), colour));
    }
    s += fmt::format("set title {}\n", gnuplot_quote(fmt::format("{}: {:g} bits per texel", formats[f], bits)));
    s += "plot ";
    for (size_t i = 0; i < plots.size(); ++i) s += (i ? ", \\\n     " : "") + plots[i];
    s += "\n";
  }
  s += "unset multiplot\n";
  write_chart_file(dir.path() / "chart.gp", s, output);
  finish_chart(dir.path() / "chart.gp", chart, output);
}

}  // namespace specula::profile
