#pragma once
// reflection (DESIGN §7, issue 5): incident and reflected wave heights and the reflection
// coefficient K_R from wave gauges along the flume (the incident wave travels towards +x).
// Every sample finds the free surface at each gauge with surfaceElevation's method
// (surfaceLevel()), keeps the records, and analyses them (ReflectionAnalysis.hpp;
// formulas.md (d)) by Goda & Suzuki (1976) on a pair of gauges and by Mansard & Funke (1980)
// on all of them (three or more).
//
//   NAME
//   {
//       type            reflection;
//       gauges          ((4 0) (4.25 0) (4.6 0));  // (x y); y ignored in 2D
//       depth           0.5;         // still-water depth d of the dispersion relation; by
//                                    // default stillWaterLevel - bedLevel
//       stillWaterLevel 0.5;         // as surfaceElevation (also bedLevel, surface)
//       period          1.2;         // regular waves: the analysis at f = 1/T (or frequency f;)
//       // band         (0.4 1.5);   // else: every DFT bin in this band [Hz] (default: all)
//       window          (10 20);     // [s] the samples analysed (default: all)
//       methods         (GodaSuzuki MansardFunke);  // default: both with 3+ gauges
//       pair            (0 1);       // the gauges of GodaSuzuki (default the first two)
//       analysisInterval 5;          // optional: also a row every 5 s of the run
//       g               9.81;        // default: |g| of constant/physicalProperties, else 9.81
//       writeInterval   0.01;        // sampling, as every function object
//   }
//
// Writes postProcessing/NAME/<startTime>/reflection.dat: '#' lines (gauges, settings, the
// spacing of each method), a column line, and one row per analysis: Time (of the last sample)
// t0 t1 (the samples used), then per method Hi Hr KR. A row is written when the run passes
// the window's end, every analysisInterval, and at finish() unless the window's row is written
// already. H = 2 sqrt(2 E) (the height of a regular wave; Hm0 = sqrt(2) H for a spectrum).
// Also surfaceElevation.dat of the gauges (eta relative to stillWaterLevel).
// A singular spacing (dl near n L/2 at the period, or over the whole band) is an error at
// `gauges`; a spacing outside Goda & Suzuki's range, or a partly unresolved band, a warning.
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "functionObjects/FunctionObject.hpp"
#include "functionObjects/probes/ProbeFile.hpp"
#include "functionObjects/reflection/ReflectionAnalysis.hpp"
#include "functionObjects/surfaceElevation/SurfaceElevation.hpp"

namespace sph {

class Reflection : public FunctionObject {
 public:
  Reflection(const std::string& name, const Dictionary& dict, const FunctionObjectContext& ctx);
  void finish() override;

  struct Analysis {
    reflection::Method method;
    std::vector<std::size_t> gauges;  // indices into gauges()
    reflection::Settings settings;
  };
  const std::vector<Vec3>& gauges() const { return gauges_; }
  const std::vector<Analysis>& analyses() const { return analyses_; }
  // The results of the last row written (one per analysis; empty before the first).
  const std::vector<reflection::Result>& lastResults() const { return last_; }
  const std::filesystem::path& file() const { return path_; }

 protected:
  void sample(const ParticleStore& ps, double time) override;

 private:
  void analyseAndWrite(double time);
  void warn(const std::string& message) const;

  std::vector<Vec3> gauges_;
  SurfaceSettings surface_;
  std::optional<double> stillWaterLevel_;
  std::vector<Analysis> analyses_;
  double t0_, t1_;
  bool windowGiven_ = false, windowWritten_ = false;
  double analysisInterval_ = 0, nextAnalysis_ = 0;
  double lastRowTime_ = std::numeric_limits<double>::quiet_NaN();  // time of the last row
  std::string where_;  // "file:line" of the dictionary, for warnings
  std::vector<double> times_;
  std::vector<std::vector<double>> eta_;  // [gauge][sample], relative to stillWaterLevel
  std::vector<std::vector<double>> column_;  // per gauge: fluid near its line (surfaceColumn)
  std::vector<reflection::Result> last_;
  std::unique_ptr<ProbeFile> etaFile_;
  std::filesystem::path path_;
  std::ofstream os_;
};

}  // namespace sph
