// kinsph reproduce fig4 … fig12 | all [--out-dir DIR] [--threads N]: the paper's §6 figures.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <vector>

#include "tools/commands.hpp"
#include "tools/options.hpp"
#include "tools/reproduce/reproduce_figures.hpp"

namespace kinsph::cli {

namespace {

struct FigureEntry {
  const char* name;
  std::function<void(FigureContext&)> run;
};

const std::vector<FigureEntry>& figure_table() {
  static const std::vector<FigureEntry> table = {
      {"fig4", [](FigureContext& c) { figure_4_or_5(c, 4); }},
      {"fig5", [](FigureContext& c) { figure_4_or_5(c, 5); }},
      {"fig6", figure_6},
      {"fig7", figure_7},
      {"fig8", figure_8},
      {"fig9", figure_9},
      {"fig10", [](FigureContext& c) { figure_10_11(c, true, false); }},
      {"fig11", [](FigureContext& c) { figure_10_11(c, false, true); }},
      {"fig12", figure_12},
  };
  return table;
}

std::string allowed_figures() {
  std::string s;
  for (const auto& f : figure_table()) s += std::string(s.empty() ? "" : "|") + f.name;
  return s + "|all";
}

}  // namespace

int reproduce_command(Options& o) {
  const std::vector<std::string>& wanted = o.names;
  if (wanted.empty()) throw UsageError{"reproduce: no figure named (allowed: " + allowed_figures() + ")"};
  std::vector<std::string> figures;
  for (const auto& w : wanted) {
    if (w == "all") {
      for (const auto& f : figure_table()) figures.emplace_back(f.name);
      continue;
    }
    bool known = false;
    for (const auto& f : figure_table()) known = known || w == f.name;
    if (!known) throw UsageError{"reproduce: unknown figure '" + w + "' (allowed: " + allowed_figures() + ")"};
    figures.push_back(w);
  }
  // fig10 and fig11 together also give the error-vs-N comparison of the two kernels.
  const auto has = [&](const char* n) { return std::find(figures.begin(), figures.end(), n) != figures.end(); };
  const bool both_10_11 = has("fig10") && has("fig11");

  if (o.given("threads")) omp_set_num_threads(static_cast<int>(o.integer("threads", 1)));
  const std::string dir = o.text("out-dir");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw UsageError{"option --out-dir: cannot create directory '" + dir + "' (allowed: a writable directory path)"};
  std::FILE* summary = std::fopen((dir + "/reproduce_summary.txt").c_str(), "w");
  if (!summary) throw UsageError{"option --out-dir: cannot write in '" + dir + "' (allowed: a writable directory path)"};
  const bool draw = gnuplot_available();
  FigureContext ctx(dir, summary, draw);
  if (!draw) ctx.note("reproduce: gnuplot is missing: the CSVs are written, the PNGs are not (install gnuplot-nox)");

  const auto start = std::chrono::steady_clock::now();
  bool done_10_11 = false;
  for (const auto& name : figures) {
    const auto t0 = std::chrono::steady_clock::now();
    if ((name == "fig10" || name == "fig11") && both_10_11) {
      if (done_10_11) continue;
      figure_10_11(ctx, true, true);
      done_10_11 = true;
    } else {
      for (const auto& f : figure_table())
        if (name == f.name) f.run(ctx);
    }
    ctx.note("  [%s: %.1f s]", name.c_str(),
             std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  ctx.note("reproduce: %zu figure(s), %d check(s) failed, %d picture(s) not drawn, %.1f s in all, output in %s",
           figures.size(), ctx.failures(), ctx.plot_failures(),
           std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), dir.c_str());
  std::fclose(summary);
  // 3: a check of the physics failed; 4: every check passed but pictures are missing.
  if (ctx.failures() > 0) return 3;
  return ctx.plot_failures() > 0 ? 4 : 0;
}

}  // namespace kinsph::cli
