#pragma once
// What the XML files SUMO loads from a network folder (layout.json's vehicle types, parking, additional
// and route files) may ask of SUMO. A network folder is often someone else's download, and SUMO writes
// wherever its files say: detectors (inductionLoop, e1Detector, laneAreaDetector, e2Detector,
// entryExitDetector, e3Detector, instantInductionLoop), vTypeProbe, routeProbe, edgeData and laneData
// (file=), calibrators (output=), timedEvents saving TLS states, switches or programs (dest=), the SSM
// and ToC devices and rerouting output of a vType or vehicle (<param key="device.ssm.file"> and any
// other device.*.file or *.output param). The rule: no such attribute at all, wherever its path points
// (a relative one lands in the network folder); ergopark writes the outputs it needs under --out.
// Attributes naming a file SUMO would read (edgesFile, a variableSpeedSign's file) are refused too:
// SUMO would open them unchecked (a FIFO would hang it). <include href=...> is followed, the included
// file checked as an input (io::check_input) and scanned by the same rule; a DOCTYPE (external entities
// SUMO's parser would read) is refused.
#include <filesystem>
#include <string>
#include <vector>

namespace ergopark::sumo {

// One message per refused element of `file` and of the files it includes, each "file:line: element
// attribute=\"value\": ..."; empty when SUMO may load it. Throws io::InputFileError for `file` itself.
std::vector<std::string> loaded_file_problems(const std::filesystem::path& file);

}  // namespace ergopark::sumo
