#include "profile/roughness_plot.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "core/error.h"
#include "profile/child_process.h"
#include "profile/gnuplot.h"

namespace specula::profile {
namespace {

struct Line {
  std::string mapping;
  int size = 0;
  bool parallax = false;
  std::vector<const MethodResult*> points;
};

}  // namespace

void plot_roughness(const std::filesystem::path& output, const std::vector<MethodResult>& results, const std::string& title,
                    PlotSize size) {
  const std::string where = output.string();
  const std::string term = results_chart_terminal(output, results, size);
  std::vector<Line> lines;
  std::map<std::string, int> colours;
  std::map<int, int> dashes;
  for (const MethodResult& r : results) {
    if (!r.roughness) throw InputError(where, fmt::format("result {} size {} has no roughness", r.mapping, r.size));
    colours.emplace(r.mapping, int(colours.size()) + 1);
    dashes.emplace(r.size, 0);
    auto it = std::find_if(lines.begin(), lines.end(), [&](const Line& l) {
      return l.mapping == r.mapping && l.size == r.size && l.parallax == r.parallax;
    });
    if (it == lines.end()) it = lines.insert(lines.end(), Line{r.mapping, r.size, r.parallax, {}});
    it->points.push_back(&r);
  }
  int dash = 0;
  for (auto& [texels, d] : dashes) d = ++dash;  // solid for the smallest size

  TempDir dir("specula-chart-");
  const std::filesystem::path chart = dir.path() / ("chart" + output.extension().string());
  std::string s = fmt::format("set terminal {}\nset output {}\nset title {}\n", term, gnuplot_quote(chart.string()),
                              gnuplot_quote(title));
  s += "set xlabel 'roughness of the mirrors'\nset ylabel 'PSNR vs antialiased ray-traced reference (dB, reflective pixels)'\n";
  s += "set grid\nset key below box\nset xrange [-0.02:1.02]\n";
  std::vector<std::string> plots;
  for (size_t i = 0; i < lines.size(); ++i) {
    Line& l = lines[i];
    std::sort(l.points.begin(), l.points.end(), [](const MethodResult* a, const MethodResult* b) { return *a->roughness < *b->roughness; });
    std::string data;
    for (const MethodResult* r : l.points)
      if (std::isfinite(r->psnr_aa_db)) data += fmt::format("{} {}\n", *r->roughness, r->psnr_aa_db);
    const std::string file = fmt::format("line{}.dat", i);
    write_chart_file(dir.path() / file, data, output);
    // 7: filled circle, 9: filled triangle.
    plots.push_back(fmt::format("{} using 1:2 with linespoints lw 1.5 lc {} dt {} pt {} title {}",
                                gnuplot_quote((dir.path() / file).string()), colours.at(l.mapping), dashes.at(l.size),
                                l.parallax ? 9 : 7,
                                gnuplot_quote(fmt::format("{} {}{}", l.mapping, l.size, l.parallax ? " + parallax" : ""))));
  }
  s += "plot ";
  for (size_t i = 0; i < plots.size(); ++i) s += (i ? ", \\\n     " : "") + plots[i];
  write_chart_file(dir.path() / "chart.gp", s + "\n", output);
  finish_chart(dir.path() / "chart.gp", chart, output);
}

}  // namespace specula::profile
