// Figures of `swarmrl report`: gnuplot scripts and their data files in RUN/figures/.
#include "app/commands/report_figures.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace swarmrl::cli {
namespace fs = std::filesystem;
namespace {

// Reads `columns` of progress.csv as a whitespace data file for gnuplot. The
// `optional` ones, newer than some runs, are NaN (a gap) where a run has none.
std::string learning_curve_data(const fs::path& csv_path, const std::vector<std::string>& columns,
                                const std::vector<std::string>& optional = {}) {
  std::ifstream in(csv_path);
  if (!in)
    throw std::runtime_error("cannot read '" + csv_path.string() + "': is this a run directory?");
  const auto split = [](const std::string& line) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    std::string item;
    while (std::getline(s, item, ',')) cells.push_back(item);
    return cells;
  };
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> names = split(line);
  const auto index_of = [&names](const std::string& c) {  // -1: not in this run's header
    const auto at = std::find(names.begin(), names.end(), c);
    return at == names.end() ? -1 : static_cast<int>(at - names.begin());
  };
  std::vector<int> index;
  for (const auto& c : columns) {
    index.push_back(index_of(c));
    if (index.back() < 0) throw std::runtime_error(csv_path.string() + ": no column '" + c + "'");
  }
  for (const auto& c : optional) index.push_back(index_of(c));
  std::string out;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line);
    for (std::size_t i = 0; i < index.size(); ++i) {
      const bool have = index[i] >= 0 && index[i] < static_cast<int>(cells.size());
      out += (i ? " " : "") + (have ? cells[index[i]] : std::string("NaN"));
    }
    out += "\n";
  }
  return out;
}

std::string quote(const fs::path& p) {
  std::string q = "'";  // built in steps: g++ 12 warns (-Wrestrict) on "'" + s + "'"
  q += p.string();
  q += '\'';
  return q;
}

// The opening of a figure of rows x columns panels: the PNG, its size and
// font, and the title over all panels.
void multiplot(std::ostream& g, const fs::path& png, const std::string& size, int font_size,
               std::size_t rows, std::size_t columns, const std::string& title) {
  g << "set terminal pngcairo size " << size << " font 'Sans," << font_size << "'\n"
    << "set output " << quote(png) << "\n"
    << "set multiplot layout " << rows << "," << columns << " title '" << title << "'\n";
}

// A gnuplot data file: one line per row, its label, then two numbers per
// evaluated policy (a figure's pair of columns for each).
template <class Label, class Pair>
std::string paired_columns(std::size_t rows, const std::vector<Evaluated>& evals, Label label,
                           Pair pair) {
  std::ostringstream d;
  for (std::size_t r = 0; r < rows; ++r) {
    d << label(r);
    for (const auto& e : evals) {
      const auto [a, b] = pair(e, r);
      d << " " << a << " " << b;
    }
    d << "\n";
  }
  return d.str();
}

constexpr const char* kPolicyColours[] = {"#2060a0", "#60a0e0", "#c03030", "#30a030", "#a060c0"};
constexpr std::size_t kColours = std::size(kPolicyColours);

}  // namespace

void figure_learning_curve(const fs::path& run, const fs::path& figures,
                           const std::vector<Evaluated>& evals) {
  const fs::path data = figures / "learning_curve.dat";
  write_file(data,
             learning_curve_data(run / "progress.csv",
                                 {"timesteps_total", "episode_reward_mean", "full_coverage_rate"},
                                 {"crash_rate", "cross_bad", "cross_good"}));
  std::ostringstream g;
  multiplot(g, figures / "fig3_learning_curve.png", "2000,500", 11, 1, 3,
            "Learning curve (Fig. 3): training episodes (mean of the last 100)");
  g << "set grid\nset key bottom right\nset xlabel 'agent-steps'\n"
    << "set ylabel 'mission return'\n";
  g << "plot " << quote(data)
    << " using 1:2 with lines lw 2 lc rgb '#2060a0' title 'PPO policy (training)'";
  for (std::size_t i = 0; i < evals.size(); ++i) {
    g << ", " << evals[i].report.mean_return << " with lines dt 2 lw 2 lc rgb '"
      << kPolicyColours[i % kColours] << "' title '" << evals[i].name << " (eval)'";
  }
  g << "\nset ylabel 'full-coverage rate, crash rate'\nset yrange [0:1.05]\n";
  g << "plot " << quote(data)
    << " using 1:3 with lines lw 2 lc rgb '#2060a0' title 'PPO policy (training)', " << quote(data)
    << " using 1:4 with lines lw 1 lc rgb '#c03030' title 'crash rate (training)'";
  for (std::size_t i = 0; i < evals.size(); ++i) {
    g << ", " << evals[i].report.full_coverage_rate << " with lines dt 2 lw 2 lc rgb '"
      << kPolicyColours[i % kColours] << "' title '" << evals[i].name << " (eval)'";
  }
  // The condition rule while it is learned (or lost): columns 5 and 6 are
  // the CROSS shares of the bad and the good UAVs' moves per iteration; runs
  // from before them leave the panel empty.
  g << "\nset ylabel 'CROSS share of moves'\nset yrange [0:1.05]\n";
  g << "plot " << quote(data) << " using 1:5 with lines lw 2 lc rgb '#c03030' title 'bad UAVs', "
    << quote(data) << " using 1:6 with lines lw 2 lc rgb '#30a030' title 'good UAVs'";
  for (std::size_t i = 0; i < evals.size(); ++i) {
    g << ", " << evals[i].report.wind_load_bad[1] << " with lines dt 2 lw 1 lc rgb '"
      << kPolicyColours[i % kColours] << "' title '" << evals[i].name << " bad (eval)'";
  }
  g << "\nunset multiplot\n";
  run_gnuplot(g.str());
}

void figure_visit_histogram(const fs::path& figures, const std::vector<Evaluated>& evals,
                            int missions) {
  const fs::path data = figures / "visit_histogram.dat";
  const std::size_t bins = evals.front().report.visit_histogram_mean.size();
  write_file(
      data,
      paired_columns(
          bins, evals, [](std::size_t v) { return std::to_string(v); },
          [](const Evaluated& e, std::size_t v) {
            return std::pair{e.report.visit_histogram_mean[v], e.report.visit_histogram_std[v]};
          }));
  std::ostringstream g;
  multiplot(g, figures / "fig4_visit_histogram.png", "1500,450", 11, 1, evals.size(),
            "Cell visits (Fig. 4): free cells with v visits, mean +- std over " +
                std::to_string(missions) + " missions");
  g << "set style fill solid 0.7 border -1\nset boxwidth 0.7\nset grid ytics\n"
    << "set xlabel 'visits v'\nset ylabel 'cells'\nset xtics 1\nset yrange [0:*]\n";
  for (std::size_t i = 0; i < evals.size(); ++i) {
    g << "set title '" << evals[i].name << "'\n"
      << "plot " << quote(data) << " using 1:" << 2 + 2 * i
      << " with boxes lc rgb '#7090c0' notitle, '' using 1:" << 2 + 2 * i << ":" << 3 + 2 * i
      << " with yerrorbars lc rgb 'black' pt 0 notitle\n";
  }
  g << "unset multiplot\n";
  run_gnuplot(g.str());
}

void figure_wind_load(const fs::path& figures, const std::vector<Evaluated>& evals) {
  const fs::path data = figures / "wind_load.dat";
  const char* classes[] = {"HEAD", "CROSS", "TAIL"};
  write_file(data, paired_columns(
                       3, evals, [&](std::size_t c) { return std::string(classes[c]); },
                       [](const Evaluated& e, std::size_t c) {
                         return std::pair{e.report.wind_load_bad[c], e.report.wind_load_good[c]};
                       }));
  std::ostringstream g;
  multiplot(g, figures / "fig5_wind_load.png", "1500,450", 11, 1, evals.size(),
            "Wind load by condition (Fig. 5): share of moves per load class, worse vs better UAV");
  g << "set style data histogram\nset style histogram cluster gap 1\nset style fill solid 0.8 "
       "border -1\n"
    << "set boxwidth 0.9\nset yrange [0:1]\nset grid ytics\nset ylabel 'share of moves'\nset key "
       "top left\n";
  for (std::size_t i = 0; i < evals.size(); ++i) {
    g << "set title '" << evals[i].name << "'\n"
      << "plot " << quote(data) << " using " << 2 + 2 * i
      << ":xtic(1) lc rgb '#c05030' title 'bad UAV', '' using " << 3 + 2 * i
      << " lc rgb '#3070b0' title 'good UAV'\n";
  }
  g << "unset multiplot\n";
  run_gnuplot(g.str());
}

ConditionBand condition_band(const std::vector<EpisodeTrace>& missions, bool good, int steps) {
  ConditionBand band;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  band.mean.assign(steps + 1, nan);
  band.p10.assign(steps + 1, nan);
  band.p90.assign(steps + 1, nan);
  std::vector<double> values;
  for (int k = 0; k <= steps; ++k) {
    values.clear();
    for (const auto& m : missions) {
      const int last = std::min<int>(k, static_cast<int>(m.steps.size()));
      for (int i = 0; i < m.num_uavs; ++i) {
        if ((m.conditions[i] >= m.good_condition) != good) continue;
        values.push_back(last == 0 ? m.conditions[i] : m.steps[last - 1].conditions[i]);
      }
    }
    if (values.empty()) return band;
    band.uavs = static_cast<int>(values.size());
    std::sort(values.begin(), values.end());
    double sum = 0;
    for (double v : values) sum += v;
    const auto rank = [&](double q) {
      const auto r = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())));
      return values[std::max<std::size_t>(r, 1) - 1];
    };
    band.mean[k] = sum / static_cast<double>(values.size());
    band.p10[k] = rank(0.1);
    band.p90[k] = rank(0.9);
  }
  return band;
}

void figure_condition_over_mission(const fs::path& figures, const std::vector<Evaluated>& evals,
                                   const std::vector<std::vector<EpisodeTrace>>& missions) {
  int steps = 1;
  for (const auto& ms : missions) {
    for (const auto& m : ms) steps = std::max(steps, static_cast<int>(m.steps.size()));
  }
  std::vector<ConditionBand> bands;  // per policy: bad, good
  for (const auto& ms : missions) {
    bands.push_back(condition_band(ms, false, steps));
    bands.push_back(condition_band(ms, true, steps));
  }
  const fs::path data = figures / "condition_over_mission.dat";
  std::ostringstream d;
  d << "# step, then per policy: bad mean p10 p90, good mean p10 p90\n";
  for (int k = 0; k <= steps; ++k) {
    d << k;
    for (const auto& b : bands) d << " " << b.mean[k] << " " << b.p10[k] << " " << b.p90[k];
    d << "\n";
  }
  write_file(data, d.str());
  std::ostringstream g;
  // One panel per policy and group (bad above, good below), on the same axes;
  // the other policies' means in grey for comparison.
  multiplot(g, figures / "condition_over_mission.png",
            std::to_string(380 * evals.size() + 100) + ",820", 10, 2, evals.size(),
            "Condition over the mission: mean and 10-90 % band over the UAVs of " +
                std::to_string(missions.front().size()) +
                " missions (an ended mission keeps its last condition)");
  g << "set grid\nset key top right font ',9'\nset xlabel 'step'\nset ylabel 'condition'\n"
    << "set yrange [0:1]\nset xrange [0:" << steps << "]\nset style fill solid 0.3 noborder\n";
  for (int group = 0; group < 2; ++group) {
    for (std::size_t p = 0; p < evals.size(); ++p) {
      const ConditionBand& b = bands[2 * p + group];
      const std::size_t col = 2 + 6 * p + 3 * group;
      g << "set title '" << evals[p].name << ": UAVs that started " << (group == 0 ? "bad" : "good")
        << " (" << b.uavs << ")' noenhanced\n";
      if (b.uavs == 0) {
        g << "set label 1 'no such UAV' at graph 0.5,0.5 center\nplot NaN notitle\nunset label 1\n";
        continue;
      }
      // Band first, then the others' means over it, then this policy's mean on top.
      g << "plot " << quote(data) << " using 1:" << col + 1 << ":" << col + 2
        << " with filledcurves lc rgb '" << kPolicyColours[p % kColours] << "' title '10-90 %'";
      for (std::size_t o = 0; o < evals.size(); ++o) {
        if (o == p || bands[2 * o + group].uavs == 0) continue;
        g << ", '' using 1:" << 2 + 6 * o + 3 * group
          << " with lines lw 1 lc rgb '#909090' notitle";
      }
      g << ", NaN with lines lw 1 lc rgb '#909090' title 'other policies', '' using 1:" << col
        << " with lines lw 2 lc rgb '" << kPolicyColours[p % kColours] << "' title 'mean'\n";
    }
  }
  g << "unset multiplot\n";
  run_gnuplot(g.str());
}

void figure_failure_rates(const fs::path& figures, const std::vector<Evaluated>& evals) {
  const fs::path data = figures / "failure_rates.dat";
  const auto value = [](const std::optional<double>& v) { return v ? *v : std::nan(""); };
  std::ostringstream d;
  d << "metric";
  for (const auto& e : evals) d << " " << e.name;
  d << "\n";
  const auto row = [&](const char* name, auto get) {
    d << name;
    for (const auto& e : evals) d << " " << get(e.report);
    d << "\n";
  };
  row("availability", [](const env::EvalReport& r) { return r.availability; });
  row("failure_rate", [](const env::EvalReport& r) { return r.failure_rate; });
  row("wearout_rate", [](const env::EvalReport& r) { return r.wearout_rate; });
  row("full_coverage_rate_after_failure",
      [&](const env::EvalReport& r) { return value(r.full_coverage_rate_after_failure); });
  write_file(data, d.str());
  const double n = static_cast<double>(evals.size());
  std::ostringstream g;
  g << "set terminal pngcairo size 1200,550 font 'Sans,11'\n"
    << "set output " << quote(figures / "failure_rates.png") << "\n"
    << "set title 'Availability and failures over " << evals.front().report.missions
    << " missions (n/a: no mission with a failure)' noenhanced\n"
    << "set style data histogram\nset style histogram cluster gap 1\nset style fill solid 0.8 "
       "border -1\n"
    << "set boxwidth 0.9\nset yrange [0:1.12]\nset ytics 0,0.2,1\nset grid ytics\nset ylabel "
       "'share'\n"
    << "set key top center horizontal noenhanced autotitle columnheader\nset xtics noenhanced\n"
    << "set datafile missing 'nan'\n"
    << "plot ";
  for (std::size_t p = 0; p < evals.size(); ++p) {
    const double offset = (static_cast<double>(p) - (n - 1) / 2) / (n + 1);
    const std::size_t col = 2 + p;
    g << (p ? ", " : "") << quote(data) << " using " << col << (p ? "" : ":xtic(1)") << " lc rgb '"
      << kPolicyColours[p % kColours] << "', '' using ($0+" << offset << "):(valid(" << col
      << ") ? column(" << col << ") : 0):(valid(" << col << ") ? sprintf('%.2f', column(" << col
      << ")) : 'n/a') with labels offset 0,0.7 font ',9' notitle";
  }
  g << "\n";
  run_gnuplot(g.str());
}

const EpisodeTrace* dynamic_mission(const std::vector<EpisodeTrace>& missions) {
  const auto failure = [](const EpisodeTrace& m) {
    for (int i = 0; i < m.num_uavs; ++i) {
      if (m.failure_step(i) > 0) return true;
    }
    return false;
  };
  const auto shift = [](const EpisodeTrace& m) {
    return m.wind_shifted(static_cast<int>(m.steps.size()));
  };
  for (const auto& m : missions) {
    if (failure(m) && shift(m)) return &m;
  }
  for (const auto& m : missions) {
    if (failure(m)) return &m;
  }
  for (const auto& m : missions) {
    if (shift(m)) return &m;
  }
  return nullptr;
}

}  // namespace swarmrl::cli
