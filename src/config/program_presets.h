// program_presets.h: the FT4 test programs as step lists (docs/ft4.md).
//
//   paper                         fill, settle, one downward test at -5 deg, 100 mm/s, no
//                                 conditioning (the paper's procedure, section 2.5);
//   stability-variable-flow-rate  fill, settle, conditioning, split, then conditioning + test
//                                 for tests 1..7 at 100 mm/s and 8..11 at 100, 70, 40, 10 mm/s;
//                                 each test is a downward -5 deg traverse and the return upward
//                                 at +5 deg; BFE = E7, SI = E7/E1, FRI = E11/E8;
//   specific-energy               fill, settle, conditioning, split, then conditioning + test
//                                 cycles; SE = mean energy of the last two upward traverses /
//                                 split mass (mJ/g).
//   compressibility, shear-cell, wall-friction
//                                 the FT4 modules (docs/ft4.md section 12): fill, settle,
//                                 conditioning, [consolidate with the piston,] split, then one
//                                 compress / shear / wall-shear step per normal stress (the shear
//                                 cell's first shear step, stress 0, is the initial pre-shear);
// Every speed, angle, height and count is a [program] key (docs/config.md); the FT4 values that
// could not be verified from a primary source are flagged there.
#pragma once

#include "config/config.h"

namespace rheo {

// Fills program.steps from program.preset ("custom" keeps the given steps; "none" leaves them
// empty). `with_fill`: start with fill + settle (false when the bed comes from a file).
void expand_program(ProgramConfig& program, bool with_fill);

const char* step_kind_name(ProgramStepKind k);

}  // namespace rheo
