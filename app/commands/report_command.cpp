// `swarmrl report --run runs/NAME`: evaluates the run's best checkpoint,
// sampling its actions and greedy, and the three baselines on the same
// missions, and draws the paper's figures with gnuplot into runs/NAME/figures/
// (learning curve: Fig. 3; cell-visit histogram with error bars: Fig. 4; wind
// load by condition: Fig. 5; one rendered mission each: Fig. 2), plus
// runs/NAME/report.md with every evaluation metric of the five side by side
// (another checkpoint than best.ckpt: eval-STEM/, figures-STEM/, report-STEM.md;
// another run's: eval-OTHER-STEM/, ...).
// A run with dynamics on also gets condition over the mission, availability
// and failure rates, and one rendered mission with a failure per policy
// (report_figures.h).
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

#include "app/commands.h"
#include "app/commands/report_figures.h"
#include "app/policy_factory.h"
#include "app/render/episode_render.h"
#include "env/episode_log.h"
#include "env/eval_metrics.h"
#include "env/rollout.h"
#include "env/scenario.h"
#include "idl/config_io.h"
#include "learner/checkpoint.h"

namespace swarmrl::cli {
namespace {
namespace fs = std::filesystem;

std::string fmt(double v, int digits = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// How best.ckpt was chosen, for the report's first line.
std::string best_choice(const pb::Checkpoint& meta) {
  if (meta.has_best_score()) {
    const bool coverage = meta.best_by() == pb::FULL_COVERAGE_RATE;
    return std::string("best.ckpt's score (") +
           (coverage ? "full-coverage rate" : "mean training return") + " over the newest " +
           std::to_string(meta.best_window_episodes()) + " training missions, `trainer.best_by`) " +
           fmt(meta.best_score(), coverage ? 3 : 1);
  }
  if (meta.has_best_reward()) return "best training mean return " + fmt(meta.best_reward(), 1);
  return "no training episode had ended";
}

std::string fmt(const std::optional<double>& v, int digits = 3) {
  return v ? fmt(*v, digits) : "n/a";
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
  const auto interval = [](const std::array<double, 2>& c) { return fmt(c[0]) + "-" + fmt(c[1]); };
  row("full-coverage rate, 95% interval",
      [&](const env::EvalReport& r) { return interval(r.full_coverage_ci95); });
  row("crash rate", [](const env::EvalReport& r) { return fmt(r.crash_rate); });
  row("crash rate, 95% interval", [&](const env::EvalReport& r) { return interval(r.crash_ci95); });
  row("INEFFICIENT rate", [](const env::EvalReport& r) { return fmt(r.inefficient_rate); });
  row("mean steps of a COMPLETE mission",
      [](const env::EvalReport& r) { return fmt(r.mean_steps_complete, 1); });
  row("mean mission return", [](const env::EvalReport& r) { return fmt(r.mean_return, 1); });
  row("mean energy cost per move, good UAV",
      [](const env::EvalReport& r) { return fmt(r.mean_energy_cost_good); });
  row("mean energy cost per move, bad UAV",
      [](const env::EvalReport& r) { return fmt(r.mean_energy_cost_bad); });
  // Dynamics (always present: 0 or n/a on static missions).
  row("availability", [](const env::EvalReport& r) { return fmt(r.availability); });
  row("failure rate", [](const env::EvalReport& r) { return fmt(r.failure_rate); });
  row("wear-out rate", [](const env::EvalReport& r) { return fmt(r.wearout_rate); });
  row("full-coverage rate after a failure",
      [](const env::EvalReport& r) { return fmt(r.full_coverage_rate_after_failure); });
  row("mean condition loss, bad UAVs",
      [](const env::EvalReport& r) { return fmt(r.mean_condition_loss_bad); });
  row("mean condition loss, good UAVs",
      [](const env::EvalReport& r) { return fmt(r.mean_condition_loss_good); });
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

// The run's own best.ckpt reports into eval/, figures/, report.md; any other
// checkpoint beside them, so that one report does not overwrite another:
// "-STEM" (eval-latest/, report-latest.md), or "-RUN-STEM" for a checkpoint of
// another run (runs/RUN/checkpoints/STEM.ckpt).
std::string report_suffix(const fs::path& run, const fs::path& ckpt) {
  std::error_code ec;
  const fs::path own = run / "checkpoints";
  const bool ours = fs::equivalent(ckpt.parent_path().empty() ? "." : ckpt.parent_path(), own, ec);
  const std::string stem = ckpt.stem().string();
  if (ours) return stem == "best" ? "" : "-" + stem;
  const fs::path dir = fs::absolute(ckpt, ec).parent_path();
  const std::string origin =
      dir.filename() == "checkpoints" ? dir.parent_path().filename().string() + "-" : "";
  return "-" + origin + stem;
}

}  // namespace

Command add_report_command(CLI::App& parent) {
  struct Options {
    std::string run;
    std::string checkpoint = "best";
    int episodes = 100;
    std::uint64_t seed = 1000;
  };
  auto options = std::make_shared<Options>();
  Command command =
      make_command(parent, "report",
                   "Evaluate a run's checkpoint and the baselines (baseline, baseline-wind, "
                   "baseline-replan); figures (gnuplot) and report.md into the run");
  CLI::App& app = *command.app;
  app.add_option("--run", options->run, "Run directory (runs/NAME)")
      ->required()
      ->check(CLI::ExistingDirectory);
  app.add_option("--checkpoint", options->checkpoint, "best | latest | a checkpoint file")
      ->capture_default_str();
  add_ranged_option(app, "--episodes", options->episodes, "Evaluation missions per policy", 1,
                    1000000);
  app.add_option("--seed", options->seed,
                 "Seed of the evaluation missions (the same for every policy)")
      ->capture_default_str();
  command.run = [options] {
    const fs::path run(options->run);
    const pb::Config config = config::load_config_file((run / "config.pbtxt").string());
    const env::Scenario scenario = env::Scenario::from_config(config.env());
    std::string ckpt = options->checkpoint;
    if (ckpt == "best" || ckpt == "latest")
      ckpt = (run / "checkpoints" / (ckpt + ".ckpt")).string();
    const pb::Checkpoint meta = learner::read_checkpoint(ckpt);
    const std::string suffix = report_suffix(run, ckpt);
    const std::string figures_name = "figures" + suffix;
    const fs::path figures = run / figures_name;
    const fs::path eval_dir = run / ("eval" + suffix);
    fs::create_directories(figures);
    fs::create_directories(eval_dir);

    // The checkpoint twice: sampling its actions, as in training, and greedy
    // (RLlib's explore=False), which is how a fielded swarm would fly it.
    std::vector<Evaluated> evals = {{"policy", "checkpoint:" + ckpt, {}, {}},
                                    {"policy-greedy", "checkpoint:" + ckpt, {}, {}, true},
                                    {"baseline", "baseline", {}, {}},
                                    {"baseline-wind", "baseline-wind", {}, {}},
                                    {"baseline-replan", "baseline-replan", {}, {}}};
    for (auto& e : evals) {
      const auto policy = make_policy(e.spec, config, options->seed, e.greedy);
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
      std::cerr << e.name << ": full coverage " << fmt(e.report.full_coverage_rate)
                << ", CROSS bad " << fmt(e.report.wind_load_bad[1]) << " / good "
                << fmt(e.report.wind_load_good[1]) << "\n";
    }

    figure_learning_curve(run, figures, evals);
    figure_visit_histogram(figures, evals, options->episodes);
    figure_wind_load(figures, evals);
    std::vector<std::vector<EpisodeTrace>> missions;
    for (const auto& e : evals) {
      std::ifstream log(e.log_path);
      missions.push_back(read_episodes(log, e.log_path));
      run_gnuplot(png_script(missions.back().front(),
                             (figures / ("fig2_mission_" + e.name + ".png")).string()));
    }
    // Dynamics: condition, failures and one mission with a failure per policy.
    std::ostringstream dynamics_md;
    if (scenario.dynamics_on()) {
      figure_condition_over_mission(figures, evals, missions);
      figure_failure_rates(figures, evals);
      dynamics_md
          << "## Dynamics\n\n"
          << "![condition over the mission](" << figures_name << "/condition_over_mission.png)\n\n"
          << "![availability and failures](" << figures_name << "/failure_rates.png)\n\n"
          << "One mission with a failure (and a wind shift if one has both) per policy: a diamond "
             "marks where a UAV failed (label: step and cause), triangles where the UAVs were when "
             "the wind shifted; the top and right border arrows show the new wind, the bottom and "
             "left ones the old.\n\n";
      for (std::size_t p = 0; p < evals.size(); ++p) {
        const EpisodeTrace* m = dynamic_mission(missions[p]);
        if (m == nullptr) {
          dynamics_md << "No mission of " << evals[p].name << " had a failure or a wind shift.\n\n";
          continue;
        }
        const std::string png = "failure_mission_" + evals[p].name + ".png";
        run_gnuplot(png_script(*m, (figures / png).string()));
        dynamics_md << "![mission " << m->episode << ", " << evals[p].name << "](" << figures_name
                    << "/" << png << ")\n\n";
      }
    }

    std::ostringstream md;
    md << "# Report: " << run.filename().string() << "\n\n"
       << "Checkpoint `" << ckpt << "`: iteration " << meta.iteration() << ", "
       << meta.timesteps_total() << " agent-steps, " << fmt(meta.elapsed_s(), 0)
       << " s of training; " << best_choice(meta) << ".\n\n"
       << "Evaluation: " << options->episodes << " missions, seed " << options->seed
       << " (the same missions for every policy); `policy` samples its actions, "
          "`policy-greedy` takes the most probable one.\n\n"
       << metrics_table(evals) << "\n"
       << "Wind load counts the moves of steps in which a good and a bad UAV are both active and "
          "their "
          "conditions span at least 0.5.\n\n"
       << "## Figures\n\n"
       << "![learning curve](" << figures_name << "/fig3_learning_curve.png)\n\n"
       << "![cell visits](" << figures_name << "/fig4_visit_histogram.png)\n\n"
       << "![wind load](" << figures_name << "/fig5_wind_load.png)\n\n";
    for (const auto& e : evals) {
      md << "![mission 0, " << e.name << "](" << figures_name << "/fig2_mission_" << e.name
         << ".png)\n\n";
    }
    md << dynamics_md.str();
    const fs::path report_md = run / ("report" + suffix + ".md");
    write_file(report_md, md.str());
    std::cout << "report: " << report_md.string() << "\n";
    return 0;
  };
  return command;
}

}  // namespace swarmrl::cli
