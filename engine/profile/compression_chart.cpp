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

constexpr size_t kMaxFormats = 6;  // a 2x3 grid
constexpr int kWidth = 1200, kHeight = 900;

// Fails on what no chart can show: nothing, or a non-finite or non-positive PSNR or speed.
void check_points(const std::string& where, const std::vector<CompressionPoint>& points) {
  if (points.empty()) throw InputError(where, "no results to chart");
  for (const auto& p : points)
    if (!std::isfinite(p.psnr_db) || !std::isfinite(p.mpix_s) || p.psnr_db <= 0 || p.mpix_s <= 0)
      throw InputError(where, fmt::format("{} {} {} has a non-finite or non-positive PSNR or speed", p.format, p.encoder, p.quality));
}

// A data file's columns split at blanks: a label keeps one word.
std::string one_word(std::string label) {
  std::replace_if(label.begin(), label.end(), [](unsigned char c) { return std::isspace(c) || c == '"'; }, '_');
  return label;
}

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
  check_points(where, points);
  const std::vector<std::string> formats = formats_of(points);
  if (formats.size() > kMaxFormats) throw InputError(where, fmt::format("more than {} formats to chart", kMaxFormats));
  std::map<std::string, int> colours;  // one gnuplot colour index per encoder, in order of appearance
  for (const auto& p : points) colours.emplace(p.encoder, int(colours.size()) + 1);

  TempDir dir("specula-chart-");
  const auto file = [&](const std::string& name) { return gnuplot_quote((dir.path() / name).string()); };
  const std::filesystem::path chart = dir.path() / ("chart" + output.extension().string());
  std::string s = fmt::format("set terminal {}\nset output {}\n", term, gnuplot_quote(chart.string()));
  s += fmt::format("set multiplot layout 2,{} title {}\n", formats.size() > 4 ? 3 : 2, gnuplot_quote(title));
  s += "set logscale x\nset grid\nset key below horizontal font ',8'\n";
  s += "set xlabel 'encode speed, Mpix/s on one thread'\nset ylabel 'pooled PSNR (dB)'\n";
  for (size_t f = 0; f < formats.size(); ++f) {
    std::vector<std::string> plots;
    double bits = 0;
    for (const auto& [encoder, colour] : colours) {
      std::string data;
      for (const auto& p : points)
        if (p.format == formats[f] && p.encoder == encoder) {
          data += fmt::format("{} {} {}\n", p.mpix_s, p.psnr_db, one_word(p.quality));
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

void plot_compression_bits(const std::filesystem::path& output, const std::vector<CompressionPoint>& points,
                           const std::string& title) {
  const std::string where = output.string();
  const std::string term = gnuplot_terminal(output, kWidth, kHeight);
  check_points(where, points);
  std::map<std::string, int> colours, shapes;  // gnuplot colour per encoder, point type per format
  for (const auto& p : points) colours.emplace(p.encoder, int(colours.size()) + 1);
  const int kPointTypes[] = {7, 5, 9, 11, 13, 15};
  for (const auto& p : formats_of(points)) shapes.emplace(p, kPointTypes[shapes.size() % 6]);
  // The rows of each bit rate side by side, spread over 2.4 bits around it.
  std::map<double, int> at_rate, placed;
  for (const auto& p : points) ++at_rate[p.bits_per_texel];
  const auto x_of = [&](const CompressionPoint& p) {
    const int n = at_rate[p.bits_per_texel], i = placed[p.bits_per_texel]++;
    return p.bits_per_texel + (n > 1 ? 2.4 * (double(i) / double(n - 1) - 0.5) : 0.0);
  };
  std::map<std::pair<std::string, std::string>, std::string> data;  // by encoder and format
  for (const auto& p : points)
    data[{p.encoder, p.format}] += fmt::format("{} {} {}\n", x_of(p), p.psnr_db,
                                                one_word(fmt::format("{} {} {:.3g}", p.format, p.quality, p.mpix_s)));

  TempDir dir("specula-chart-");
  const std::filesystem::path chart = dir.path() / ("chart" + output.extension().string());
  std::string s = fmt::format("set terminal {}\nset output {}\n", term, gnuplot_quote(chart.string()));
  s += fmt::format("set title {}\n", gnuplot_quote(title));
  double lo = 1e9, hi = 0;
  for (const auto& [rate, n] : at_rate) lo = std::min(lo, rate), hi = std::max(hi, rate);
  s += fmt::format("set xrange [{}:{}]\nset xtics (", lo - 2, hi + 2);
  for (auto it = at_rate.begin(); it != at_rate.end(); ++it) s += fmt::format("{}{:g}", it == at_rate.begin() ? "" : ", ", it->first);
  s += ")\nset grid\nset key below horizontal font ',9'\n";
  s += "set xlabel 'bits per texel (the rows of one rate side by side; labels: format, quality, Mpix/s on one thread)'\n";
  s += "set ylabel 'pooled PSNR (dB)'\n";
  std::vector<std::string> plots;
  for (const auto& [key, rows] : data) {
    const std::string name = fmt::format("e{}_f{}.dat", colours[key.first], shapes[key.second]);
    write_chart_file(dir.path() / name, rows, output);
    const std::string quoted = gnuplot_quote((dir.path() / name).string());
    plots.push_back(fmt::format("{} using 1:2 with points pt {} ps 1.3 lc {} title {}", quoted, shapes[key.second], colours[key.first],
                                gnuplot_quote(key.first + " " + key.second)));
    plots.push_back(fmt::format("{} using 1:2:3 with labels rotate by 60 left offset char 0.4,0.4 font ',7' tc lt {} notitle", quoted,
                                colours[key.first]));
  }
  s += "plot ";
  for (size_t i = 0; i < plots.size(); ++i) s += (i ? ", \\\n     " : "") + plots[i];
  s += "\n";
  write_chart_file(dir.path() / "chart.gp", s, output);
  finish_chart(dir.path() / "chart.gp", chart, output);
}

}  // namespace specula::profile
