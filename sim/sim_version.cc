// Anchor translation unit so the sim library exists before its components land.
namespace purkinje::sim {
const char* SimComponentName() { return "sim"; }
}  // namespace purkinje::sim
