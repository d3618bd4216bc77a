// erosion export DIR --model fluent|oka|finnie|generic: the study's rates
// fitted to a CFD erosion model's form (sweeps/cfd_export.hpp), printed, and
// written with a plot of the fit against the data to DIR/exports/.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/input_error.hpp"
#include "sweeps/cfd_export.hpp"
#include "sweeps/cli/command.hpp"
#include "sweeps/cli/exit_codes.hpp"
#include "sweeps/report.hpp"

namespace erosion::cli {
namespace {

namespace fs = std::filesystem;

class Export : public Command {
 public:
  CLI::App* add_to(CLI::App& app) override {
    auto* c = app.add_subcommand("export", "fit a finished study's rates to a CFD erosion model (fluent, oka, finnie, generic)");
    c->add_option("DIR", dir_)->required();
    c->add_option("--model", model_, "fluent | oka | finnie | generic")->required();
    c->add_option("--rates", rates_, "five-impact (default) | steady");
    c->add_option("--format", format_, "text (default) | json | csv");
    c->add_flag("--no-plot", no_plot_, "do not draw the fit against the data");
    return c;
  }

  int run() override {
    ExportModel model;
    if (!export_model_from_name(model_, model))
      throw InputError("--model", "must be one of fluent, oka, finnie, generic (got \"" + model_ + "\")");
    if (rates_ != "five-impact" && rates_ != "steady")
      throw InputError("--rates", "must be five-impact or steady (got \"" + rates_ + "\")");
    if (format_ != "text" && format_ != "json" && format_ != "csv")
      throw InputError("--format", "must be text, json or csv (got \"" + format_ + "\")");
    const nlohmann::json summary = read_summary(dir_);
    const RateSource source = rates_ == "steady" ? RateSource::steady_state : RateSource::five_impact;
    if (source == RateSource::steady_state && summary.value("steady_state", nlohmann::json(nullptr)).is_null())
      throw InputError("--rates", "steady needs a study run with \"rate\": {\"steady_state\": true}");
    std::vector<LeftOutPoint> left_out;
    const std::vector<RatePoint> points = summary_rate_points(summary, source, left_out, model == ExportModel::generic);
    const nlohmann::json& mat = summary.at("spec").at("target").at("material");
    const double hv = mat.contains("hardness") ? mat["hardness"].value("vickers_pa", 0.0) * 1e-9 : 0.0;
    ExportFit fit = fit_export(model, points, hv);
    fit.left_out.insert(fit.left_out.begin(), left_out.begin(), left_out.end());
    const nlohmann::json e = export_json(summary, source, fit);
    const fs::path out = fs::path(dir_) / "exports";
    fs::create_directories(out);
    const std::string stem = model_ + "-" + rates_;
    {
      const fs::path tmp = out / ("." + stem + ".json.tmp");
      std::ofstream f(tmp);
      f << e.dump(2) << "\n";
      f.close();
      if (!f) throw std::runtime_error("cannot write " + tmp.string());
      fs::rename(tmp, out / (stem + ".json"));
    }
    if (format_ == "json") std::printf("%s\n", e.dump(2).c_str());
    else if (format_ == "csv") std::printf("%s", export_csv(e).c_str());
    else std::printf("%s", export_text(e).c_str());
    std::fflush(stdout);
    if (no_plot_) return kOk;
    const char* env = std::getenv("EROSION_SCRIPTS_DIR");
    const std::string scripts = env ? env : std::string(EROSION_SOURCE_DIR) + "/scripts";
    const std::string cmd = "/usr/bin/python3 '" + scripts + "/plot_export.py' '" + (out / (stem + ".json")).string() + "'";
    if (std::system(cmd.c_str()) != 0) {
      std::fprintf(stderr, "plotting failed (%s)\n", cmd.c_str());
      return kIoError;
    }
    return kOk;
  }

 private:
  std::string dir_, model_, rates_ = "five-impact", format_ = "text";
  bool no_plot_ = false;
};

}  // namespace

std::unique_ptr<Command> make_export_command() { return std::make_unique<Export>(); }

}  // namespace erosion::cli
