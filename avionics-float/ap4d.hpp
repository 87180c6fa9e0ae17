#pragma once
// The 4D autopilot in float form (docs/ap4d.md): avionics-fixed/ap4d.hpp's laws in physical units,
// and the full-auto engagement steps MODEIL and APEXEC take from it.

#include "harness/routine.hpp"

namespace sharp::avionics_float {

// AP4DLT (IRMODE 1): the bank command on G4DBEG's cross-track error and reference bank.
void ap4dlt(harness::FloatBlock c);
// AP4DVT (IPMODE 1): the FPA law on the trajectory's flight-path angle less the height correction.
void ap4dvt(harness::FloatBlock c);
// AP4DSP (4D speed, IATENG 4 with an axis in 4D): IAS select's knob IASDSP set to G4DBEG's IG4VC.
void ap4dsp(harness::FloatBlock c);

namespace fourd {

inline constexpr double kFullAuto = 1;  // mode 1, the button ID(2) (B-3)

// MODEIL: a press of FULL AUTO, ID(2), arms mode 1 on the three axes and is taken.
void take_press(harness::FloatBlock c);
// APEXEC's pitch engage: a full-auto arm waits for the guidance; the glide slope (mode
// `glideslope`) is armed behind the 4D vertical mode and engages from it on the last segment.
void pitch_engage(harness::FloatBlock c, double glideslope);
// APEXEC's roll engage: a full-auto arm waits for the guidance.
void roll_engage(harness::FloatBlock c);
// APEXEC's armed speed mode: true when it engaged one (APEXEC stops there). The full-auto arm waits
// for an axis in 4D and engages IAS select (`select`), which AP4DSP feeds.
bool speed_engage(harness::FloatBlock c, double select);

}  // namespace fourd

}  // namespace sharp::avionics_float
