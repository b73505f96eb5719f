#include "functionObjects/reflection/Reflection.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <numbers>
#include <sstream>

#include "core/PhysicalProperties.hpp"
#include "waves/Dispersion.hpp"

namespace sph {

SPH_REGISTER(FunctionObject, Reflection, "reflection");

namespace {

constexpr int width = ProbeFile::width;
constexpr std::size_t minSamples = 8;
constexpr int bandChecks = 200;  // frequencies tried across a band for the spacing check

double gravityOf(const Dictionary& dict, const FunctionObjectContext& ctx) {
  if (dict.found("g")) return dict.getScalar("g");
  const auto file = ctx.caseRoot / "constant" / "physicalProperties";
  if (std::filesystem::exists(file)) return PhysicalProperties::read(Dictionary::read(file)).g.norm();
  return waves::standardGravity;
}

std::pair<double, double> readPair(const Dictionary& dict, const std::string& key, const std::string& what) {
  const std::vector<double> v = dict.getScalarList(key);
  if (v.size() != 2 || !(v[0] < v[1])) dict.error(key, "expected " + what);
  return {v[0], v[1]};
}

}  // namespace

Reflection::Reflection(const std::string& name, const Dictionary& dict, const FunctionObjectContext& ctx)
    : FunctionObject(name, dict, ctx),
      t0_(-std::numeric_limits<double>::infinity()),
      t1_(std::numeric_limits<double>::infinity()),
      where_(dict.file() + ":" + std::to_string(dict.line())) {
  if (!(ctx.h > 0))
    dict.error("type",
               "reflection needs the smoothing length h of the run (got " + std::to_string(ctx.h) + ")");
  gauges_ = readGauges(dict, "gauges");
  if (gauges_.size() < 2) dict.error("gauges", "expected at least two gauges along the flume");
  surface_.h = ctx.h;
  surface_.dimension = ctx.dimension;
  surface_.periodX = ctx.period.x();
  surface_.periodY = ctx.period.y();
  surface_.bedLevel = dict.getScalarOr("bedLevel", 0.0);
  surface_.highest = dict.getChoiceOr("surface", {"bedConnected", "highest"}, "bedConnected") == "highest";
  if (dict.found("stillWaterLevel")) stillWaterLevel_ = dict.getScalar("stillWaterLevel");
  double depth = 0;
  if (dict.found("depth"))
    depth = dict.getScalar("depth");
  else if (stillWaterLevel_)
    depth = *stillWaterLevel_ - surface_.bedLevel;
  else
    dict.error("depth", "expected the still-water depth (depth, or stillWaterLevel above bedLevel)");
  if (!(depth > 0)) dict.error(dict.found("depth") ? "depth" : "stillWaterLevel", "expected a depth > 0");
  const double g = gravityOf(dict, ctx);
  if (!(g > 0)) dict.error("g", "expected g > 0");

  // What is analysed: one frequency, or a band of the spectrum.
  reflection::Settings base;
  base.depth = depth, base.g = g;
  if (dict.found("period") + dict.found("frequency") + dict.found("band") > 1)
    dict.error(dict.found("band") ? "band" : "frequency", "give one of period, frequency or band");
  if (dict.found("period")) {
    const double T = dict.getScalar("period");
    if (!(T > 0)) dict.error("period", "expected a wave period > 0 [s]");
    base.frequency = 1 / T;
  } else if (dict.found("frequency")) {
    const double f = dict.getScalar("frequency");
    if (!(f > 0)) dict.error("frequency", "expected a wave frequency > 0 [Hz]");
    base.frequency = f;
  } else if (dict.found("band")) {
    std::tie(base.fMin, base.fMax) = readPair(dict, "band", "a frequency band (fMin fMax) [Hz], fMin < fMax");
    if (!(base.fMin > 0)) dict.error("band", "expected fMin > 0");
  }
  if (dict.found("window")) {
    std::tie(t0_, t1_) = readPair(dict, "window", "a time window (t0 t1) [s], t0 < t1");
    windowGiven_ = true;
  }
  analysisInterval_ = dict.getScalarOr("analysisInterval", 0.0);
  if (analysisInterval_ < 0) dict.error("analysisInterval", "expected an interval >= 0 [s] (0: none)");

  // The methods and their gauges.
  std::vector<std::string> methods;
  if (dict.found("methods"))
    methods = dict.getWordList("methods");
  else
    methods = gauges_.size() >= 3 ? std::vector<std::string>{"GodaSuzuki", "MansardFunke"}
                                  : std::vector<std::string>{"GodaSuzuki"};
  if (methods.empty()) dict.error("methods", "expected at least one method (GodaSuzuki MansardFunke)");
  for (const std::string& m : methods) {
    Analysis a;
    if (m == "GodaSuzuki") {
      a.method = reflection::Method::GodaSuzuki;
      a.gauges = {0, 1};
      if (dict.found("pair")) {
        const std::vector<double> p = dict.getScalarList("pair");
        if (p.size() != 2 || p[0] == p[1] || p[0] < 0 || p[1] < 0 || p[0] >= double(gauges_.size()) ||
            p[1] >= double(gauges_.size()) || p[0] != std::floor(p[0]) || p[1] != std::floor(p[1]))
          dict.error("pair", "expected two different gauge indices (i j), from 0 to " +
                                 std::to_string(gauges_.size() - 1));
        a.gauges = {std::size_t(p[0]), std::size_t(p[1])};
      }
    } else if (m == "MansardFunke") {
      a.method = reflection::Method::MansardFunke;
      if (gauges_.size() < 3) dict.error("methods", "MansardFunke needs at least three gauges");
      for (std::size_t i = 0; i < gauges_.size(); ++i) a.gauges.push_back(i);
    } else {
      dict.error("methods", "Unknown method '" + m + "'; valid: GodaSuzuki MansardFunke");
    }
    a.settings = base;
    a.settings.method = a.method;
    for (const std::size_t i : a.gauges) a.settings.x.push_back(gauges_[i].x());
    // The spacing at the period, or over the band: singular is an error, doubtful a warning.
    if (base.frequency) {
      bool fatal = false;
      const std::string problem = reflection::spacingProblem(a.settings, *base.frequency, fatal);
      if (fatal) dict.error("gauges", std::string(reflection::methodName(a.method)) + ": " + problem);
      if (!problem.empty()) warn(std::string(reflection::methodName(a.method)) + ": " + problem);
    } else if (std::isfinite(base.fMax)) {
      int bad = 0;
      for (int i = 0; i <= bandChecks; ++i) {
        bool fatal = false;
        reflection::spacingProblem(a.settings, base.fMin + (base.fMax - base.fMin) * i / bandChecks, fatal);
        bad += fatal;
      }
      if (bad == bandChecks + 1)
        dict.error("gauges", std::string(reflection::methodName(a.method)) +
                                 ": the gauges cannot separate incident and reflected waves at any frequency "
                                 "of the band (spacing near multiples of L/2)");
      if (bad > 0) {
        std::ostringstream os;
        os << reflection::methodName(a.method) << ": " << std::setprecision(3)
           << 100.0 * bad / (bandChecks + 1)
           << " % of the band is not resolved by the gauge spacing (near dl = n L/2) and is left out";
        warn(os.str());
      }
    }
    analyses_.push_back(std::move(a));
  }

  eta_.resize(gauges_.size());
  column_.resize(gauges_.size());
  if (!writes()) return;  // MPI: process 0 writes
  const auto dir = outputDir();
  etaFile_ = std::make_unique<ProbeFile>(dir / "surfaceElevation.dat", "Gauge", gauges_, 2);
  path_ = dir / "reflection.dat";
  os_.open(path_);
  if (!os_) throw FatalError("Cannot open '" + path_.string() + "' for writing");
  os_ << std::setprecision(8);
  os_ << "# reflection: incident and reflected waves (Goda & Suzuki 1976; Mansard & Funke 1980)\n"
      << "# H = 2 sqrt(2 E), E = sum |Z|^2/2 over the analysed frequencies (Hm0 = sqrt(2) H); KR = Hr/Hi\n";
  for (std::size_t i = 0; i < gauges_.size(); ++i)
    os_ << "# Gauge " << i << " (" << gauges_[i].x() << ' ' << gauges_[i].y() << ")\n";
  os_ << "# depth " << depth << " g " << g;
  if (base.frequency)
    os_ << " frequency " << *base.frequency << " (period " << 1 / *base.frequency << ", L "
        << 2 * std::numbers::pi / waves::wavenumber(2 * std::numbers::pi * *base.frequency, depth, g) << ")";
  else
    os_ << " band (" << base.fMin << ' ' << base.fMax << ")";
  if (windowGiven_) os_ << " window (" << t0_ << ' ' << t1_ << ")";
  os_ << '\n';
  for (const Analysis& a : analyses_) {
    os_ << "# " << reflection::methodName(a.method) << " gauges (";
    for (std::size_t i = 0; i < a.gauges.size(); ++i) os_ << (i ? " " : "") << a.gauges[i];
    os_ << ")";
    if (base.frequency)
      os_ << " conditioning "
          << reflection::conditioning(waves::wavenumber(2 * std::numbers::pi * *base.frequency, depth, g),
                                      a.settings.x);
    os_ << '\n';
  }
  os_ << '#' << std::setw(width - 1) << "Time" << ' ' << std::setw(width) << "t0" << ' ' << std::setw(width)
      << "t1";
  for (const Analysis& a : analyses_)
    for (const char* c : {"_Hi", "_Hr", "_KR"})
      os_ << ' ' << std::setw(width) << (std::string(reflection::methodName(a.method)) + c);
  os_ << std::endl;
}

void Reflection::warn(const std::string& message) const {
  std::cerr << "Warning: " << where_ << ": reflection '" << name() << "': " << message << '\n';
}

void Reflection::sample(const ParticleStore& ps, double time) {
  const bool keep = time >= t0_ - 1e-12 && time <= t1_ + 1e-12;
  surfaceColumns(ps, gauges_, surface_, column_);
  gatherColumns(column_, context().comm);  // the whole columns, from every process
  const double dx = ps.dx > 0 ? ps.dx : surface_.h / 1.5;
  if (etaFile_) etaFile_->beginRow(time);
  for (std::size_t g = 0; g < gauges_.size(); ++g) {
    const double eta = surfaceFromColumn(column_[g], dx, surface_) - stillWaterLevel_.value_or(0);
    if (etaFile_) etaFile_->value(eta);
    if (keep) eta_[g].push_back(eta);
  }
  if (etaFile_) etaFile_->endRow();
  if (keep) times_.push_back(time);
  if (windowGiven_ && !windowWritten_ && time >= t1_ - 1e-12) {
    analyseAndWrite(time);
    windowWritten_ = true;
  } else if (analysisInterval_ > 0 && keep) {
    if (times_.size() == 1) nextAnalysis_ = time + analysisInterval_;
    if (time >= nextAnalysis_ - 1e-12) {
      analyseAndWrite(time);
      nextAnalysis_ +=
          analysisInterval_ * std::max(1.0, std::floor((time - nextAnalysis_) / analysisInterval_) + 1);
    }
  }
}

void Reflection::analyseAndWrite(double time) {
  if (!writes()) return;
  if (times_.size() < minSamples) {
    warn("too few samples to analyse (" + std::to_string(times_.size()) + ")");
    os_ << "# " << time << ": too few samples (" << times_.size() << ")" << std::endl;
    return;
  }
  std::vector<reflection::Result> results;
  try {
    for (const Analysis& a : analyses_) {
      std::vector<std::vector<double>> records;
      for (const std::size_t i : a.gauges) records.push_back(eta_[i]);
      results.push_back(reflection::analyse(a.settings, times_, records));
      for (const std::string& w : results.back().warnings) warn(w);
    }
  } catch (const FatalError& e) {
    warn(std::string("no analysis at t = ") + std::to_string(time) + ": " + e.what());
    os_ << "# " << time << ": " << e.what() << std::endl;
    return;
  }
  os_ << std::setw(width) << std::setprecision(10) << time << std::setprecision(8) << ' ' << std::setw(width)
      << times_.front() << ' ' << std::setw(width) << times_.back();
  for (const reflection::Result& r : results)
    os_ << ' ' << std::setw(width) << r.hi << ' ' << std::setw(width) << r.hr << ' ' << std::setw(width)
        << r.kr;
  os_ << std::endl;
  last_ = std::move(results);
  lastRowTime_ = time;
}

void Reflection::finish() {
  if (!etaFile_) return;
  etaFile_->flush();
  if (!(windowGiven_ && windowWritten_) && !times_.empty() && times_.back() != lastRowTime_) {
    if (windowGiven_) warn("the run ended before the window's end; analysing the samples it has");
    analyseAndWrite(times_.back());
  }
  os_.flush();
}

}  // namespace sph
