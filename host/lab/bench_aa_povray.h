// bench_aa_povray.h — POV-Ray 3.7's own antialiasing curve for `eclair-lab bench-aa --povray DIR`:
// +AM1 and +AM2 at several +A thresholds (+R3), and no antialiasing, each timed (POV-Ray's trace
// time, +WT2) and measured against POV-Ray's own reference of the same .pov file (+AM1 +A0.0
// +R9: 81 jittered samples in every pixel, cached). Its errors are comparable with each other
// only: POV-Ray's image is not Eclair's, so an RMSE across the two renderers means nothing.
#pragma once

#include <string>
#include <vector>

namespace eclair {

struct PovrayAaPoint {
    std::string setting;  // "+AM1 +A0.1 +R3", "-A"
    double seconds = 0;   // POV-Ray's trace time
    double rmse = 0;      // against the reference, on the decoded 16-bit PNG values
    double maxError = 0;  // largest channel difference
};

// The curve for `pov` at width x height, the reference cached in cacheDir. Empty, with `why`
// set, when povray is missing or fails (the report prints why and goes on).
std::vector<PovrayAaPoint> povrayAaCurve(const std::string& pov, int width, int height, const std::string& cacheDir,
                                         std::string& why);

}  // namespace eclair
