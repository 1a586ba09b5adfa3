#include "ui/localise/localise_job.h"

#include <QElapsedTimer>
#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>
#include <cmath>
#include <exception>

#include "core/common/log.h"

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

namespace {

constexpr double kTableBandM = 0.006;  // points this close to the plane count as table (as the localiser)

/// The overlays of an outcome, in the part frame.
void prepareOverlays(LocaliseOutcome& out, const core::Mesh& mesh) {
  const core::Localisation& loc = out.localisation;
  const bool posed = out.localised && (loc.verdict == core::LocaliseVerdict::kOk ||
                                       loc.verdict == core::LocaliseVerdict::kAmbiguous);
  const Eigen::Isometry3d T_depth_partView = posed ? loc.T_depth_part : out.T_depth_partNominal;
  const Eigen::Isometry3d T_part_depth = T_depth_partView.inverse();
  const Eigen::AlignedBox3d bounds = mesh.bounds();
  const double radius = 0.5 * Eigen::Vector2d(bounds.sizes().x(), bounds.sizes().y()).norm();
  const double crop = std::max(1.6 * radius, radius + 0.12);
  const Eigen::Vector3d centre = bounds.center();
  const bool plane = out.localised && loc.planeFound;

  std::vector<Eigen::Vector3d> points;
  std::vector<QRgb> colours;
  const core::DepthCloud& cloud = *out.cloud;
  points.reserve(cloud.size() / 4);
  colours.reserve(cloud.size() / 4);
  const int step = 2;
  for (int v = 0; v < std::max(1, cloud.height); v += step) {
    for (int u = 0; u < cloud.width; u += step) {
      const size_t i = static_cast<size_t>(v) * static_cast<size_t>(cloud.width) + static_cast<size_t>(u);
      if (i >= cloud.points.size() || !cloud.valid(i)) continue;
      const Eigen::Vector3d p_depth = cloud.points[i].cast<double>();
      const Eigen::Vector3d p = T_part_depth * p_depth;
      if (Eigen::Vector2d(p.x() - centre.x(), p.y() - centre.y()).norm() > crop) continue;
      points.push_back(p);
      if (plane && std::abs(loc.plane.signedDistance(p_depth)) <= kTableBandM) {
        colours.push_back(qRgb(150, 162, 176));  // table
      } else if (plane) {
        colours.push_back(qRgb(240, 178, 62));  // anything standing on (or below) the table
      } else {
        colours.push_back(qRgb(180, 184, 190));
      }
    }
  }
  out.cloudOverlay = PartView::prepareOverlay(points, colours);

  if (plane) {
    // A square of the plane under the part, centred on the part origin's projection.
    const Eigen::Vector3d n = loc.plane.normal;
    Eigen::Vector3d o = T_depth_partView * centre;
    o -= n * loc.plane.signedDistance(o);
    const Eigen::Vector3d a = n.unitOrthogonal();
    const Eigen::Vector3d b = n.cross(a);
    std::vector<Eigen::Vector3d> corners = {o + crop * (a + b), o + crop * (-a + b), o + crop * (-a - b),
                                            o + crop * (a - b)};
    for (Eigen::Vector3d& c : corners) c = T_part_depth * c;
    out.planeOverlay = PartView::prepareOverlay(corners, std::vector<QRgb>(4, qRgb(110, 190, 200)), true);
  }
  if (out.localised && !loc.measuredBoundary.empty()) {
    const Eigen::Isometry3d T_part_depthNominal = out.T_depth_partNominal.inverse();
    std::vector<Eigen::Vector3d> before;
    before.reserve(loc.measuredBoundary.size());
    for (const Eigen::Vector3d& p : loc.measuredBoundary) before.push_back(T_part_depthNominal * p);
    out.beforeOverlay = PartView::prepareOverlay(before, std::vector<QRgb>(before.size(), qRgb(255, 128, 0)));
    if (posed) {
      const Eigen::Isometry3d T_part_depthFound = loc.T_depth_part.inverse();
      std::vector<Eigen::Vector3d> after;
      after.reserve(loc.measuredBoundary.size());
      for (const Eigen::Vector3d& p : loc.measuredBoundary) after.push_back(T_part_depthFound * p);
      out.afterOverlay = PartView::prepareOverlay(after, std::vector<QRgb>(after.size(), qRgb(60, 200, 90)));
    }
  }
}

}  // namespace

core::LocaliseParams localiseParamsForCell(const core::CellDescription& cell, uint64_t seed) {
  core::LocaliseParams params;
  const Eigen::Isometry3d T_depth_base = cell.T_base_depth.inverse();
  const Eigen::Vector3d n = (T_depth_base.linear() * cell.tableNormal_base).normalized();
  const Eigen::Vector3d p = T_depth_base * cell.tablePoint_base;
  params.expectTable = true;
  params.expectedNormal = n;
  params.expectedD = -n.dot(p);
  params.T_base_depth = cell.T_base_depth;
  params.seed = seed;
  return params;
}

LocaliseJob::LocaliseJob(QObject* parent)
    : QObject(parent), channel_(std::make_shared<PostChannel<LocaliseJob>>(this)) {}

LocaliseJob::~LocaliseJob() {
  if (token_) token_->cancel();
  channel_->detach();
}

void LocaliseJob::start(std::shared_ptr<devices::DepthCamera> camera,
                        std::shared_ptr<const core::DepthCloud> cloud, std::shared_ptr<const core::Mesh> mesh,
                        const core::CellDescription& cell, bool localise, uint64_t seed) {
  if (running_ && token_) token_->cancel();
  const quint64 id = ++currentId_;
  token_ = std::make_shared<core::CancelToken>();
  running_ = true;
  emit started();

  auto channel = channel_;
  auto token = token_;
  auto finish = [id](LocaliseJob* job) {
    if (id != job->currentId_) return false;
    job->running_ = false;
    return true;
  };
  (void)QtConcurrent::run([channel, token, camera, cloud, mesh, cell, localise, seed, finish] {
    auto fail = [&](const core::Error& e) {
      channel->post([finish, e](LocaliseJob* job) {
        if (!finish(job)) return;
        if (e.code == core::ErrorCode::kCancelled) {
          emit job->cancelled();
        } else {
          emit job->failed(e);
        }
      });
    };
    try {
      auto progress = [channel](double fraction, const std::string& stage) {
        const QString text = QString::fromStdString(stage);
        channel->post([fraction, text](LocaliseJob* job) { emit job->progressChanged(fraction, text); });
      };
      core::JobContext context(progress, token);
      auto out = std::make_shared<LocaliseOutcome>();
      out->T_depth_partNominal = cell.T_base_depth.inverse() * cell.T_base_part;
      if (cloud) {
        out->cloud = cloud;
      } else {
        if (!camera) {
          fail(core::Error(core::ErrorCode::kInvalidArgument, "no depth camera is configured for this cell"));
          return;
        }
        context.progress(0.0, "capturing a depth frame");
        QElapsedTimer clock;
        clock.start();
        if (camera->status().state != devices::ConnectionState::kConnected) {
          if (auto c = camera->connect(); !c) {
            fail(core::Error(c.error()).withContext("connecting the depth camera"));
            return;
          }
        }
        core::Result<devices::DepthFrame> frame = camera->capture(3.0);
        if (!frame) {
          fail(core::Error(frame.error()).withContext("capturing a depth frame"));
          return;
        }
        const devices::DepthIntrinsics k = camera->intrinsics();
        core::DepthIntrinsics K = cell.depthIntrinsics;
        K.fx = k.fx;
        K.fy = k.fy;
        K.cx = k.cx;
        K.cy = k.cy;
        K.width = frame->width;
        K.height = frame->height;
        auto c = core::depthImageToCloud(frame->depthM, frame->width, frame->height, K);
        if (!c) {
          fail(core::Error(c.error()).withContext("converting the depth frame"));
          return;
        }
        out->cloud = std::make_shared<const core::DepthCloud>(std::move(c).value());
        out->captureS = static_cast<double>(clock.nsecsElapsed()) / 1e9;
      }
      out->validPoints = out->cloud->validCount();
      if (context.cancelled()) {
        fail(core::JobContext::cancelledError("capturing a depth frame"));
        return;
      }
      if (localise) {
        core::DepthIntrinsics K = cell.depthIntrinsics;
        if (camera) {
          const devices::DepthIntrinsics k = camera->intrinsics();
          K.fx = k.fx;
          K.fy = k.fy;
          K.cx = k.cx;
          K.cy = k.cy;
        }
        K.width = out->cloud->width;
        K.height = out->cloud->height;
        context.progress(0.05, "localising the part");
        core::Result<core::Localisation> loc = core::localisePart(
            *out->cloud, K, *mesh, out->T_depth_partNominal, localiseParamsForCell(cell, seed), context);
        if (!loc) {
          fail(loc.error());
          return;
        }
        out->localised = true;
        out->localisation = std::move(loc).value();
      }
      prepareOverlays(*out, *mesh);
      std::shared_ptr<const LocaliseOutcome> result = std::move(out);
      channel->post([finish, result](LocaliseJob* job) {
        if (!finish(job)) return;
        emit job->finished(result);
      });
    } catch (const std::exception& e) {
      fail(core::Error(core::ErrorCode::kInternal, std::string("localisation failed: ") + e.what()));
    }
  });
}

void LocaliseJob::cancel() {
  if (running_ && token_) token_->cancel();
}

}  // namespace ui
}  // namespace specscan
