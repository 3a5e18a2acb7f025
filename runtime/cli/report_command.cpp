// `swarmrl report --run runs/NAME`: evaluates the run's best checkpoint and
// both baselines on the same missions and draws the paper's figures with
// gnuplot into runs/NAME/figures/ (learning curve: Fig. 3; cell-visit
// histogram with error bars: Fig. 4; wind load by condition: Fig. 5; one
// rendered mission each: Fig. 2), plus runs/NAME/report.md with every
// evaluation metric of the three policies side by side.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "checkpoint.h"
#include "checkpoint_policy.h"
#include "commands.h"
#include "config_io.h"
#include "episode_log.h"
#include "episode_render.h"
#include "eval_metrics.h"
#include "policy_factory.h"
#include "rollout.h"
#include "scenario.h"

namespace swarmrl::cli {
namespace {
namespace fs = std::filesystem;

struct Evaluated {
  std::string name;   // policy, baseline, baseline-wind
  std::string spec;   // --policy spec
  env::EvalReport report;
  std::string log_path;
};

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.flush();
  if (!out) throw std::runtime_error("cannot write '" + path.string() + "'");
}

std::string fmt(double v, int digits = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}
std::string fmt(const std::optional<double>& v, int digits = 3) { return v ? fmt(*v, digits) : "n/a"; }

// Reads the columns `x` and `ys` of progress.csv as a whitespace data file for gnuplot.
std::string learning_curve_data(const fs::path& csv_path, const std::vector<std::string>& columns) {
  std::ifstream in(csv_path);
  if (!in) throw std::runtime_error("cannot read '" + csv_path.string() + "': is this a run directory?");
  std::string header;
  std::getline(in, header);
  std::vector<std::string> names;
  {
    std::stringstream s(header);
    std::string item;
    while (std::getline(s, item, ',')) names.push_back(item);
  }
  std::vector<int> index;
  for (const auto& c : columns) {
    int found = -1;
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] == c) found = static_cast<int>(i);
    }
    if (found < 0) throw std::runtime_error(csv_path.string() + ": no column '" + c + "'");
    index.push_back(found);
  }
  std::string out, line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    std::string item;
    while (std::getline(s, item, ',')) cells.push_back(item);
    for (std::size_t i = 0; i < index.size(); ++i) {
      const std::string v = index[i] < static_cast<int>(cells.size()) ? cells[index[i]] : "NaN";
      out += (i ? " " : "") + v;
    }
    out += "\n";
  }
  return out;
}

std::string quote(const fs::path& p) { return "'" + p.string() + "'"; }

void figure_learning_curve(const fs::path& run, const fs::path& figures, const std::vector<Evaluated>& evals) {
  const fs::path data = figures / "learning_curve.dat";
  write_file(data, learning_curve_data(run / "progress.csv",
                                       {"timesteps_total", "episode_reward_mean", "full_coverage_rate"}));
  std::ostringstream g;
  g << "set terminal pngcairo size 1400,500 font 'Sans,11'\n"
    << "set output " << quote(figures / "fig3_learning_curve.png") << "\n"
    << "set multiplot layout 1,2 title 'Learning curve (Fig. 3): training episodes (mean of the last 100)'\n"
    << "set grid\nset key bottom right\nset xlabel 'agent-steps'\n"
    << "set ylabel 'mission return'\n";
  g << "plot " << quote(data) << " using 1:2 with lines lw 2 lc rgb '#2060a0' title 'PPO policy (training)'";
  const char* colors[] = {"#2060a0", "#c03030", "#30a030"};
  for (std::size_t i = 0; i < evals.size(); ++i) {
    g << ", " << evals[i].report.mean_return << " with lines dt 2 lw 2 lc rgb '" << colors[i % 3] << "' title '"
      << evals[i].name << " (eval)'";
  }
  g << "\nset ylabel 'full-coverage rate'\nset yrange [0:1.05]\n";
  g << "plot " << quote(data) << " using 1:3 with lines lw 2 lc rgb '#2060a0' title 'PPO policy (training)'";
  for (std::size_t i = 0; i < evals.size(); ++i) {
    g << ", " << evals[i].report.full_coverage_rate << " with lines dt 2 lw 2 lc rgb '" << colors[i % 3]
      << "' title '" << evals[i].name << " (eval)'";
  }
  g << "\nunset multiplot\n";
  run_gnuplot(g.str());
}

void figure_visit_histogram(const fs::path& figures, const std::vector<Evaluated>& evals, int missions) {
  const fs::path data = figures / "visit_histogram.dat";
  std::ostringstream d;
  const std::size_t bins = evals.front().report.visit_histogram_mean.size();
  for (std::size_t v = 0; v < bins; ++v) {
    d << v;
    for (const auto& e : evals) {
      d << " " << e.report.visit_histogram_mean[v] << " " << e.report.visit_histogram_std[v];
    }
    d << "\n";
  }
  write_file(data, d.str());
  std::ostringstream g;
  g << "set terminal pngcairo size 1500,450 font 'Sans,11'\n"
    << "set output " << quote(figures / "fig4_visit_histogram.png") << "\n"
    << "set multiplot layout 1," << evals.size() << " title 'Cell visits (Fig. 4): free cells with v visits, mean +- std over "
    << missions << " missions'\n"
    << "set style fill solid 0.7 border -1\nset boxwidth 0.7\nset grid ytics\n"
    << "set xlabel 'visits v'\nset ylabel 'cells'\nset xtics 1\nset yrange [0:*]\n";
  for (std::size_t i = 0; i < evals.size(); ++i) {
    g << "set title '" << evals[i].name << "'\n"
      << "plot " << quote(data) << " using 1:" << 2 + 2 * i << " with boxes lc rgb '#7090c0' notitle, '' using 1:"
      << 2 + 2 * i << ":" << 3 + 2 * i << " with yerrorbars lc rgb 'black' pt 0 notitle\n";
  }
  g << "unset multiplot\n";
  run_gnuplot(g.str());
}

void figure_wind_load(const fs::path& figures, const std::vector<Evaluated>& evals) {
  const fs::path data = figures / "wind_load.dat";
  std::ostringstream d;
  const char* classes[] = {"HEAD", "CROSS", "TAIL"};
  for (int c = 0; c < 3; ++c) {
    d << classes[c];
    for (const auto& e : evals) d << " " << e.report.wind_load_bad[c] << " " << e.report.wind_load_good[c];
    d << "\n";
  }
  write_file(data, d.str());
  std::ostringstream g;
  g << "set terminal pngcairo size 1500,450 font 'Sans,11'\n"
    << "set output " << quote(figures / "fig5_wind_load.png") << "\n"
    << "set multiplot layout 1," << evals.size()
    << " title 'Wind load by condition (Fig. 5): share of moves per load class, worse vs better UAV'\n"
    << "set style data histogram\nset style histogram cluster gap 1\nset style fill solid 0.8 border -1\n"
    << "set boxwidth 0.9\nset yrange [0:1]\nset grid ytics\nset ylabel 'share of moves'\nset key top left\n";
  for (std::size_t i = 0; i < evals.size(); ++i) {
    g << "set title '" << evals[i].name << "'\n"
      << "plot " << quote(data) << " using " << 2 + 2 * i << ":xtic(1) lc rgb '#c05030' title 'bad UAV', '' using "
      << 3 + 2 * i << " lc rgb '#3070b0' title 'good UAV'\n";
  }
  g << "unset multiplot\n";
  run_gnuplot(g.str());
}

std::string metrics_table(const std::vector<Evaluated>& evals) {
  std::ostringstream t;
  t << "| metric |";
  for (const auto& e : evals) t << " " << e.name << " |";
  t << "\n|---|";
  for (std::size_t i = 0; i < evals.size(); ++i) t << "---|";
  t << "\n";
  const auto row = [&](const std::string& name, auto get) {
    t << "| " << name << " |";
    for (const auto& e : evals) t << " " << get(e.report) << " |";
    t << "\n";
  };
  row("full-coverage rate", [](const env::EvalReport& r) { return fmt(r.full_coverage_rate); });
  row("crash rate", [](const env::EvalReport& r) { return fmt(r.crash_rate); });
  row("INEFFICIENT rate", [](const env::EvalReport& r) { return fmt(r.inefficient_rate); });
  row("mean steps of a COMPLETE mission", [](const env::EvalReport& r) { return fmt(r.mean_steps_complete, 1); });
  row("mean mission return", [](const env::EvalReport& r) { return fmt(r.mean_return, 1); });
  row("mean energy cost per move, good UAV", [](const env::EvalReport& r) { return fmt(r.mean_energy_cost_good); });
  row("mean energy cost per move, bad UAV", [](const env::EvalReport& r) { return fmt(r.mean_energy_cost_bad); });
  const char* classes[] = {"HEAD", "CROSS", "TAIL"};
  for (int c = 0; c < 3; ++c) {
    row(std::string("wind load ") + classes[c] + ", bad UAV",
        [c](const env::EvalReport& r) { return fmt(r.wind_load_bad[c]); });
    row(std::string("wind load ") + classes[c] + ", good UAV",
        [c](const env::EvalReport& r) { return fmt(r.wind_load_good[c]); });
  }
  const std::size_t bins = evals.front().report.visit_histogram_mean.size();
  for (std::size_t v = 0; v < bins; ++v) {
    row("cells with " + std::to_string(v) + " visits (mean +- std)", [v](const env::EvalReport& r) {
      return fmt(r.visit_histogram_mean[v], 2) + " +- " + fmt(r.visit_histogram_std[v], 2);
    });
  }
  return t.str();
}

}  // namespace

Command add_report_command(CLI::App& parent) {
  struct Options {
    std::string run;
    std::string checkpoint = "best";
    int episodes = 100;
    std::uint64_t seed = 1000;
    bool deterministic = false;
  };
  auto options = std::make_shared<Options>();
  Command command;
  command.app = parent.add_subcommand(
      "report", "Evaluate a run's checkpoint and both baselines; figures (gnuplot) and report.md into the run");
  CLI::App& app = *command.app;
  app.add_option("--run", options->run, "Run directory (runs/NAME)")->required()->check(CLI::ExistingDirectory);
  app.add_option("--checkpoint", options->checkpoint, "best | latest | a checkpoint file")->capture_default_str();
  app.add_option("--episodes", options->episodes, "Evaluation missions per policy")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  app.add_option("--seed", options->seed, "Seed of the evaluation missions (the same for every policy)")
      ->capture_default_str();
  app.add_flag("--deterministic", options->deterministic, "The policy acts greedily (default: samples)");
  command.run = [options] {
    const fs::path run(options->run);
    const pb::Config config = config::load_config_file((run / "config.pbtxt").string());
    const env::Scenario scenario = env::Scenario::from_config(config.env());
    std::string ckpt = options->checkpoint;
    if (ckpt == "best" || ckpt == "latest") ckpt = (run / "checkpoints" / (ckpt + ".ckpt")).string();
    const pb::Checkpoint meta = learner::read_checkpoint(ckpt);
    const fs::path figures = run / "figures";
    const fs::path eval_dir = run / "eval";
    fs::create_directories(figures);
    fs::create_directories(eval_dir);

    std::vector<Evaluated> evals = {{"policy", "checkpoint:" + ckpt, {}, {}},
                                    {"baseline", "baseline", {}, {}},
                                    {"baseline-wind", "baseline-wind", {}, {}}};
    for (auto& e : evals) {
      std::unique_ptr<env::Policy> policy;
      if (e.name == "policy") {
        policy = std::make_unique<actor::CheckpointPolicy>(ckpt, scenario, options->deterministic, options->seed);
      } else {
        policy = make_policy(e.spec, config, options->seed);
      }
      env::EvalMetrics metrics;
      e.log_path = (eval_dir / (e.name + "_episodes.jsonl")).string();
      std::ofstream log(e.log_path, std::ios::binary | std::ios::trunc);
      env::EpisodeLogWriter writer(log, false);
      env::run_episodes(scenario, *policy, options->episodes, options->seed, {&metrics, &writer});
      log.flush();
      if (!log) throw std::runtime_error("cannot write '" + e.log_path + "'");
      e.report = metrics.report();
      fs::create_directories(eval_dir / e.name);
      write_file(eval_dir / e.name / "report.json", env::report_json(e.report));
      std::cerr << e.name << ": full coverage " << fmt(e.report.full_coverage_rate) << ", CROSS bad "
                << fmt(e.report.wind_load_bad[1]) << " / good " << fmt(e.report.wind_load_good[1]) << "\n";
    }

    figure_learning_curve(run, figures, evals);
    figure_visit_histogram(figures, evals, options->episodes);
    figure_wind_load(figures, evals);
    for (const auto& e : evals) {
      std::ifstream log(e.log_path);
      const EpisodeTrace trace = read_episode(log, 0, e.log_path);
      run_gnuplot(png_script(trace, (figures / ("fig2_mission_" + e.name + ".png")).string()));
    }

    std::ostringstream md;
    md << "# Report: " << run.filename().string() << "\n\n"
       << "Checkpoint `" << ckpt << "`: iteration " << meta.iteration() << ", " << meta.timesteps_total()
       << " agent-steps, " << fmt(meta.elapsed_s(), 0) << " s of training; best training mean return "
       << fmt(meta.best_reward(), 1) << ".\n\n"
       << "Evaluation: " << options->episodes << " missions, seed " << options->seed
       << " (the same missions for every policy); the policy "
       << (options->deterministic ? "acts greedily" : "samples its actions") << ".\n\n"
       << metrics_table(evals) << "\n"
       << "Wind load counts the moves of steps in which a good and a bad UAV are both active and their "
          "conditions span at least 0.5.\n\n"
       << "## Figures\n\n"
       << "![learning curve](figures/fig3_learning_curve.png)\n\n"
       << "![cell visits](figures/fig4_visit_histogram.png)\n\n"
       << "![wind load](figures/fig5_wind_load.png)\n\n";
    for (const auto& e : evals) {
      md << "![mission 0, " << e.name << "](figures/fig2_mission_" << e.name << ".png)\n\n";
    }
    write_file(run / "report.md", md.str());
    std::cout << "report: " << (run / "report.md").string() << "\n";
    return 0;
  };
  return command;
}

}  // namespace swarmrl::cli
