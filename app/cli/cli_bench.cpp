#include "app/cli/cli_bench.h"

#include <sys/resource.h>
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "app/cli/cli_bench_detection.h"
#include "app/cli/cli_bench_registration.h"
#include "app/cli/cli_bench_sim.h"
#include "app/cli/cli_common.h"
#include "core/mesh/mesh_loader.h"
#include "core/planning/exterior_filter.h"
#include "core/planning/normal_estimator.h"
#include "core/planning/region_segmenter.h"
#include "core/planning/scan_plan.h"
#include "core/planning/surface_sampler.h"

namespace specscan::app {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kDeg = M_PI / 180.0;

double peakRssMb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // Linux reports kilobytes
}

// Sample count that gives close to `targetExterior` exterior points (the ray-cast filter keeps every point of
// a closed convex part, so one correction step is enough for the demo parts).
core::Result<std::vector<int>> exteriorNear(const core::Mesh& mesh, size_t target,
                                            core::SurfaceSamples& samples) {
  size_t count = target;
  for (int attempt = 0; attempt < 3; ++attempt) {
    core::SamplingParams sp;
    sp.count = count;
    sp.seed = 1;
    auto s = core::sampleSurface(mesh, sp);
    if (!s) return s.error();
    auto ext = core::filterExterior(mesh, *s, core::ExteriorParams{});
    if (!ext) return ext.error();
    samples = std::move(*s);
    if (ext->size() == target || ext->empty()) return ext;
    count = static_cast<size_t>(std::llround(static_cast<double>(count) * target / ext->size()));
    if (attempt == 2) return ext;
  }
  return core::Error(core::ErrorCode::kInternal, "unreachable");
}

// The paper's Table I: N_E close to 4807 / 3855 / 7823 at gamma 20 / 18 / 15, both strategies.
int table1(bool quick) {
  struct Case {
    const char* part;
    size_t exterior;
  };
  const Case cases[] = {{"demo:mirror", 4807}, {"demo:mouse", 3855}, {"demo:bottle", 7823}};
  for (const auto& c : cases) {
    auto loaded = core::loadMesh(c.part);
    if (!loaded) return reportError(loaded.error());
    core::SurfaceSamples samples;
    auto ext = exteriorNear(loaded->mesh, c.exterior, samples);
    if (!ext) return reportError(ext.error());
    auto normals =
        core::estimateNormals(loaded->mesh, samples, *ext, core::NormalSource::kMeshInterpolated, 0);
    if (!normals) return reportError(normals.error());
    for (double gamma : {20.0, 18.0, 15.0}) {
      for (auto strategy : {core::SegmentationStrategy::kPaper, core::SegmentationStrategy::kFast}) {
        if (quick && strategy == core::SegmentationStrategy::kPaper && gamma < 20.0) continue;
        core::SegmentationParams sp;
        sp.gammaRad = gamma * kDeg;
        sp.strategy = strategy;
        // The fast strategy takes microseconds: repeat it and report the median, so timer noise does not
        // dominate.
        const int repeats = strategy == core::SegmentationStrategy::kFast ? 21 : 1;
        std::vector<double> times;
        core::Result<core::Segmentation> seg = core::Error(core::ErrorCode::kInternal, "not run");
        for (int r = 0; r < repeats; ++r) {
          const auto t = Clock::now();
          seg = core::segmentByNormals(*normals, sp);
          times.push_back(secondsSince(t));
          if (!seg) return reportError(seg.error());
        }
        std::sort(times.begin(), times.end());
        QJsonObject o;
        o["case"] = "table1";
        o["part"] = c.part;
        o["points"] = static_cast<double>(samples.size());
        o["N_E"] = static_cast<double>(ext->size());
        o["gamma"] = gamma;
        o["N_R"] = static_cast<double>(seg->regionCount());
        o["strategy"] = strategy == core::SegmentationStrategy::kPaper ? "paper" : "fast";
        o["segmentation_s"] = times[times.size() / 2];
        o["paper_segmentation_s"] = [&] {
          // The paper's Table I times for the same part and gamma.
          const double mirror[] = {12, 17, 26}, mouse[] = {11, 17, 34}, bottle[] = {23, 34, 68};
          const int g = gamma == 20.0 ? 0 : gamma == 18.0 ? 1 : 2;
          const std::string part = c.part;
          return part == "demo:mirror" ? mirror[g] : part == "demo:mouse" ? mouse[g] : bottle[g];
        }();
        printJsonLine(o);
      }
    }
  }
  return kExitOk;
}

// One scaling case, run in its own process so its peak memory is its own.
int scalingCase(const QString& part, size_t points) {
  auto loaded = core::loadMesh(part.toStdString());
  if (!loaded) return reportError(loaded.error());
  core::PlanParams params;
  params.sampling.count = points;
  params.coverageSamplesPerPoint = 1;
  core::JobContext job;
  const auto t = Clock::now();
  auto plan = core::planScan(loaded->mesh, params, job);
  const double planS = secondsSince(t);
  if (!plan) return reportError(plan.error());
  double pclNormalsS = 0, pclRegionS = 0;
  auto clusters = core::pclNormalsAndRegionGrowing(plan->points, 20, 20.0 * kDeg, &pclNormalsS, &pclRegionS);
  if (!clusters) return reportError(clusters.error());
  QJsonObject o;
  o["case"] = "scaling";
  o["part"] = part;
  o["points"] = static_cast<double>(points);
  o["N_E"] = static_cast<double>(plan->stats.exterior);
  o["gamma"] = plan->params.segmentation.gammaRad / kDeg;
  o["N_R"] = static_cast<double>(plan->stats.regions);
  o["strategy"] = "fast";
  o["segmentation_s"] = plan->stats.segmentationS;
  o["normals_segmentation_s"] = plan->stats.normalsS + plan->stats.segmentationS;
  o["plan_s"] = planS;
  o["patches"] = static_cast<double>(plan->stats.patches);
  o["coverage"] = plan->stats.coverage;
  o["peak_rss_mb"] = peakRssMb();
  o["pcl_normals_s"] = pclNormalsS;
  o["pcl_regiongrowing_s"] = pclRegionS;
  o["pcl_normals_regiongrowing_s"] = pclNormalsS + pclRegionS;
  o["pcl_clusters"] = static_cast<double>(*clusters);
  o["speedup_vs_pcl"] =
      (pclNormalsS + pclRegionS) / std::max(1e-9, plan->stats.normalsS + plan->stats.segmentationS);
  printJsonLine(o);
  return kExitOk;
}

}  // namespace

int runBench(const QStringList& arguments) {
  if (!arguments.isEmpty() && arguments.front() == "detection") return runDetectionBench(arguments.mid(1));
  if (!arguments.isEmpty() && arguments.front() == "sim") return runSimBench(arguments.mid(1));
  if (!arguments.isEmpty() && arguments.front() == "registration")
    return runRegistrationBench(arguments.mid(1));
  QCommandLineParser parser;
  parser.setApplicationDescription("Benchmarks; each prints one JSON object per line.");
  parser.addHelpOption();
  parser.addPositionalArgument("suite", "planning, detection, sim or registration");
  parser.addOption({"json", "JSON lines (the only output format; accepted for symmetry)."});
  parser.addOption({"quick", "Fewer and smaller cases (for smoke tests)."});
  parser.addOption({"case-part", "Internal: run one scaling case on this part.", "part"});
  parser.addOption({"case-points", "Internal: points of the scaling case.", "N"});
  if (!parser.parse(QStringList{"specscan-cli bench"} + arguments))
    return reportUsageError(parser.errorText());
  if (parser.isSet("help")) {
    std::fputs(parser.helpText().toLocal8Bit().constData(), stdout);
    return kExitOk;
  }
  const QStringList pos = parser.positionalArguments();
  if (pos.size() != 1)
    return reportUsageError("bench takes one suite name: planning, detection, sim or registration");
  if (pos.front() != "planning")
    return reportUsageError("unknown benchmark suite '" + pos.front() +
                            "' (planning, detection, sim, registration)");
  if (parser.isSet("case-part"))
    return scalingCase(parser.value("case-part"), parser.value("case-points").toULongLong());

  const bool quick = parser.isSet("quick");
  if (int rc = table1(quick); rc != kExitOk) return rc;
  const std::vector<size_t> sizes =
      quick ? std::vector<size_t>{10000} : std::vector<size_t>{10000, 100000, 1000000};
  for (size_t n : sizes) {
    QProcess child;
    child.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    child.start(QCoreApplication::applicationFilePath(),
                {"bench", "planning", "--case-part", "demo:ycb-bottle", "--case-points", QString::number(n)});
    if (!child.waitForFinished(-1) || child.exitCode() != 0)
      return reportUsageError(QString("the scaling case with %1 points failed").arg(n));
    std::fputs(child.readAllStandardOutput().constData(), stdout);
    std::fflush(stdout);
  }
  return kExitOk;
}

}  // namespace specscan::app
