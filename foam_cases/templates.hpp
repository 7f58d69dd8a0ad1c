// The fixed parts of an interFoam case, as OpenFOAM dictionaries with @KEY@ placeholders that the generator
// fills from the scene (templates.cpp). Keeping them as whole dictionaries keeps them readable as OpenFOAM
// files; nothing geometric is in them.
#pragma once

#include <map>
#include <string>

namespace mpsv::foam::templates {

// The FoamFile header every file starts with.
std::string header(const std::string& cls, const std::string& object, const std::string& location);

// Replaces every @KEY@ by its value; a placeholder without a value is an error (std::logic_error).
std::string fill(const std::string& text, const std::map<std::string, std::string>& values);

extern const char* const kU;                     // 0/U: @WALL_U@, the walls' entry (noSlip or partialSlip)
extern const char* const kPRgh;                  // 0/p_rgh
extern const char* const kAlpha;                 // 0/alpha.water
extern const char* const kG;                     // constant/g: @GX@ @GY@
extern const char* const kTransportProperties;   // @RHO_WATER@ @NU_WATER@ @RHO_AIR@ @NU_AIR@ @SIGMA@
extern const char* const kTurbulenceProperties;  // laminar
extern const char* const kFvSchemes;
extern const char* const kAlphaMules;  // interFoam's alpha.water solver block: @LIMITER_ITER@
extern const char* const kAlphaIso;    // interIsoFoam's alpha.water solver block
extern const char* const kFvSolution;  // @ALPHA@: one of the two blocks above
extern const char* const
    kControlDict;  // @APPLICATION@ @END@ @DT0@ @WRITE@ @MAX_CO@ @MAX_ALPHA_CO@ @MAX_DT@ @FUNCTIONS@
extern const char* const kBlockMeshDict;     // @X0@ @X1@ @Y0@ @Y1@ @Z1@ @NX@ @NY@
extern const char* const kDecomposeParDict;  // @N@

}  // namespace mpsv::foam::templates
