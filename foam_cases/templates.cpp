// interFoam case templates (see templates.hpp). Boundary conditions and schemes follow OpenFOAM's
// multiphase/interFoam/laminar/damBreak tutorial: walls noSlip (partialSlip for a Navier slip length) /
// fixedFluxPressure / alpha zeroGradient,
// the open top totalPressure / pressureInletOutletVelocity / inletOutlet.
#include "foam_cases/templates.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace mpsv::foam::templates {

std::string header(const std::string& cls, const std::string& object, const std::string& location) {
  return fmt::format(R"(/*--------------------------------*- C++ -*----------------------------------*\
  Written by mpsverify from a scene file; edit the scene, not this file.
\*---------------------------------------------------------------------------*/
FoamFile
{{
    version     2.0;
    format      ascii;
    class       {};
    location    "{}";
    object      {};
}}
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

)",
                     cls, location, object);
}

std::string fill(const std::string& text, const std::map<std::string, std::string>& values) {
  std::string out;
  out.reserve(text.size());
  std::size_t pos = 0;
  while (true) {
    const auto open = text.find('@', pos);
    if (open == std::string::npos) break;
    const auto close = text.find('@', open + 1);
    if (close == std::string::npos) throw std::logic_error("template: unmatched '@'");
    const std::string key = text.substr(open + 1, close - open - 1);
    const auto it = values.find(key);
    if (it == values.end()) throw std::logic_error("template: no value for @" + key + "@");
    out.append(text, pos, open - pos);
    out += it->second;
    pos = close + 1;
  }
  out.append(text, pos, std::string::npos);
  return out;
}

const char* const kU = R"(dimensions      [0 1 -1 0 0 0 0];

internalField   uniform (0 0 0);

boundaryField
{
    walls
    {
@WALL_U@
    }
    atmosphere
    {
        type            pressureInletOutletVelocity;
        value           uniform (0 0 0);
    }
    frontAndBack
    {
        type            empty;
    }
}
)";

const char* const kPRgh = R"(dimensions      [1 -1 -2 0 0 0 0];

internalField   uniform 0;

boundaryField
{
    walls
    {
        type            fixedFluxPressure;
        value           uniform 0;
    }
    atmosphere
    {
        type            totalPressure;
        p0              uniform 0;
    }
    frontAndBack
    {
        type            empty;
    }
}
)";

const char* const kAlpha = R"(dimensions      [0 0 0 0 0 0 0];

internalField   uniform 0;

boundaryField
{
    walls
    {
        type            zeroGradient;
    }
    atmosphere
    {
        type            inletOutlet;
        inletValue      uniform 0;
        value           uniform 0;
    }
    frontAndBack
    {
        type            empty;
    }
}
)";

const char* const kG = R"(dimensions      [0 1 -2 0 0 0 0];
value           (@GX@ @GY@ 0);
)";

const char* const kTransportProperties = R"(phases          (water air);

water
{
    transportModel  Newtonian;
    nu              @NU_WATER@;
    rho             @RHO_WATER@;
}

air
{
    transportModel  Newtonian;
    nu              @NU_AIR@;
    rho             @RHO_AIR@;
}

sigma           @SIGMA@;
)";

const char* const kTurbulenceProperties = R"(simulationType  laminar;
)";

const char* const kFvSchemes = R"(ddtSchemes
{
    default         Euler;
}

gradSchemes
{
    default         Gauss linear;
}

divSchemes
{
    div(rhoPhi,U)   Gauss linearUpwind grad(U);
    div(phi,alpha)  Gauss vanLeer;
    div(phirb,alpha) Gauss linear;
    div(((rho*nuEff)*dev2(T(grad(U))))) Gauss linear;
}

laplacianSchemes
{
    default         Gauss linear corrected;
}

interpolationSchemes
{
    default         linear;
}

snGradSchemes
{
    default         corrected;
}
)";

// interFoam's alpha.water controls (MULES). @LIMITER_ITER@ (nLimiterIter; the damBreak tutorial has 3) is set by
// the case writer from max_alpha_co: MULES' limiter is iterated towards its bounded solution, and the more so the
// larger the interface Courant number.
const char* const kAlphaMules = R"(    "alpha.water.*"
    {
        nAlphaCorr      2;
        nAlphaSubCycles 1;
        cAlpha          1;

        MULESCorr       yes;
        nLimiterIter    @LIMITER_ITER@;

        solver          smoothSolver;
        smoother        symGaussSeidel;
        tolerance       1e-8;
        relTol          0;
    }
)";

// interIsoFoam's alpha.water controls (isoAdvector, v1912 keys as in its multiphase/interIsoFoam/damBreak
// tutorial): isoFaceTol and surfCellTol bound the iso-face search and the interface cells, nAlphaBounds the
// bounding sweeps, snapTol snaps alpha within it to 0 or 1, clip clips the rest into [0, 1]. cAlpha is unused by
// isoAdvector but read by interfaceProperties.
const char* const kAlphaIso = R"(    "alpha.water.*"
    {
        isoFaceTol      1e-6;
        surfCellTol     1e-6;
        nAlphaBounds    3;
        snapTol         1e-12;
        clip            true;

        nAlphaSubCycles 1;
        cAlpha          1;
    }
)";

// @ALPHA@ is one of the alpha.water blocks above. The mesh is orthogonal by construction, so no non-orthogonal
// correctors. p_rgh to 1e-9 (the tutorial: 1e-7): the pressure solve's continuity error lifts alpha.water in water
// at rest above 1 step by step (by -alpha div(phi) dt); the tighter tolerance keeps it bounded (docs/results.md).
const char* const kFvSolution = R"(solvers
{
@ALPHA@
    "pcorr.*"
    {
        solver          PCG;
        preconditioner  DIC;
        tolerance       1e-5;
        relTol          0;
    }

    p_rgh
    {
        solver          PCG;
        preconditioner  DIC;
        tolerance       1e-09;
        relTol          0.05;
    }

    p_rghFinal
    {
        $p_rgh;
        relTol          0;
    }

    U
    {
        solver          smoothSolver;
        smoother        symGaussSeidel;
        tolerance       1e-06;
        relTol          0;
    }
}

PIMPLE
{
    momentumPredictor   no;
    nOuterCorrectors    1;
    nCorrectors         3;
    nNonOrthogonalCorrectors 0;
}

relaxationFactors
{
    equations
    {
        ".*" 1;
    }
}
)";

// Fields are written at the snapshot interval; the series fields (alpha.water, U) at the output interval by
// the writeObjects function object, so that series.csv has one row per output time without full snapshots.
const char* const kControlDict = R"(application     @APPLICATION@;

startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         @END@;

deltaT          @DT0@;

writeControl    adjustableRunTime;
writeInterval   @WRITE@;
purgeWrite      0;
writeFormat     ascii;
writePrecision  8;
writeCompression off;
timeFormat      general;
timePrecision   8;

runTimeModifiable no;

adjustTimeStep  yes;
maxCo           @MAX_CO@;
maxAlphaCo      @MAX_ALPHA_CO@;
maxDeltaT       @MAX_DT@;

functions
{
@FUNCTIONS@}
)";

const char* const kBlockMeshDict = R"(scale           1;

vertices
(
    (@X0@ @Y0@ 0)
    (@X1@ @Y0@ 0)
    (@X1@ @Y1@ 0)
    (@X0@ @Y1@ 0)
    (@X0@ @Y0@ @Z1@)
    (@X1@ @Y0@ @Z1@)
    (@X1@ @Y1@ @Z1@)
    (@X0@ @Y1@ @Z1@)
);

blocks
(
    hex (0 1 2 3 4 5 6 7) (@NX@ @NY@ 1) simpleGrading (1 1 1)
);

edges
(
);

boundary
(
    walls
    {
        type wall;
        faces
        (
            (0 4 7 3)
            (1 2 6 5)
            (0 1 5 4)
        );
    }
    atmosphere
    {
        type patch;
        faces
        (
            (3 7 6 2)
        );
    }
    frontAndBack
    {
        type empty;
        faces
        (
            (0 3 2 1)
            (4 5 6 7)
        );
    }
);

mergePatchPairs
(
);
)";

// Slabs across x: the mesh is wide and low, so this keeps the processor boundaries short.
const char* const kDecomposeParDict = R"(numberOfSubdomains @N@;

method          simple;

simpleCoeffs
{
    n               (@N@ 1 1);
    delta           0.001;
}
)";

}  // namespace mpsv::foam::templates
