#include "kinonav/planning/OmniPieces.h"

#include "kinonav/planning/OmniMotion.h"

#include <algorithm>
#include <cmath>

namespace kinonav {

namespace {
constexpr double kMaxPiece = 1.0;
constexpr double kTiny = 1e-9;
}  // namespace

double OmniAxisProfile::at(double t) const {
  double start = 0.0;
  for (const RampPhase& p : phases) {
    if (t < start + p.duration) return p.acceleration;
    start += p.duration;
  }
  return 0.0;
}

double OmniAxisProfile::duration() const {
  double total = 0.0;
  for (const RampPhase& p : phases) total += p.duration;
  return total;
}

void OmniAxisProfile::add(double duration, double acceleration) {
  if (duration > kTiny) phases.push_back({duration, acceleration});
}

bool appendBrake(double v, double aMax, double step, OmniAxisProfile& axis) {
  if (v == 0.0) return true;
  if (!(aMax > 0.0)) return false;
  const double T = step * std::max(1.0, std::ceil(std::fabs(v) / aMax / step - 1e-9));
  axis.add(T, -v / T);
  return true;
}

void appendSplit(const double* u, double duration, double step, std::vector<OmniPiece>& pieces) {
  const double whole = std::round(duration / step);
  const bool wholeSteps = std::fabs(whole * step - duration) <= 1e-6 * step;
  // Whole steps: chunks of floor(kMaxPiece / step) steps; otherwise equal chunks.
  const long total = wholeSteps ? std::lround(whole) : static_cast<long>(std::ceil(duration / kMaxPiece));
  const long most = wholeSteps ? std::max(1L, static_cast<long>(std::floor(kMaxPiece / step + 1e-9))) : 1L;
  const double unit = wholeSteps ? step : duration / static_cast<double>(total);
  for (long done = 0; done < total;) {
    const long k = std::min(most, total - done);
    OmniPiece p;
    std::copy(u, u + 3, p.u);
    p.duration = k * unit;
    pieces.push_back(p);
    done += k;
  }
}

void appendMerged(const OmniAxisProfile& ux, const OmniAxisProfile& uy, const OmniAxisProfile& alpha, double step,
                  std::vector<OmniPiece>& pieces, std::vector<double>* cutBuffer) {
  std::vector<double> local;
  std::vector<double>& cuts = cutBuffer != nullptr ? *cutBuffer : local;
  cuts.clear();
  cuts.reserve(1 + ux.phases.size() + uy.phases.size() + alpha.phases.size());  // one allocation
  cuts.push_back(0.0);
  for (const OmniAxisProfile* a : {&ux, &uy, &alpha}) {
    double t = 0.0;
    for (const RampPhase& p : a->phases) cuts.push_back(t += p.duration);
  }
  std::sort(cuts.begin(), cuts.end());
  for (std::size_t i = 1; i < cuts.size(); ++i) {
    double duration = cuts[i] - cuts[i - 1];
    const double whole = step * std::round(duration / step);
    if (std::fabs(whole - duration) <= 1e-6 * step) duration = whole;  // sums of whole steps stay whole
    if (duration <= kTiny) continue;
    const double mid = 0.5 * (cuts[i] + cuts[i - 1]);
    const double u[3] = {ux.at(mid), uy.at(mid), alpha.at(mid)};
    appendSplit(u, duration, step, pieces);
  }
}

void endOfPieces(const double* x, const std::vector<OmniPiece>& pieces, double* end) {
  if (end != x) std::copy(x, x + 6, end);
  for (const OmniPiece& p : pieces) OmniMotion::integrate(end, p.u, p.duration, end);
}

}  // namespace kinonav
