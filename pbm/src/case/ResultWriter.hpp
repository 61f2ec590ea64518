#pragma once
// Writes a run's results under <case>/postProcessing/<outputName>/0/:
//   timeSeries.dat/.csv    one row per output: time, solution sprayed, air
//                          flow, then per compartment and overall the number,
//                          phase volumes, sum N V^2, d10/d50/d90, liquid content,
//                          porosity, sieve GMD and GSD, and what left the grid
//   sieve.dat/.csv         mass fraction and number on each screen, overall
//   distribution.dat/.csv  the final number of granules per bin and compartment
// .dat files are OpenFOAM-style columns ('#' header, whitespace separated).
// Everything is written to a hidden temporary folder that replaces the
// previous results only once complete, so a failed run leaves no partial output.
#include <string>

#include "case/CaseDefinition.hpp"
#include "case/CaseRunner.hpp"

namespace pbm {

std::string writeResults(const CaseDefinition& c, const CaseResults& results);

} // namespace pbm
