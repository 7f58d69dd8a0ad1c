// Boundedness of alpha.water and the water volume balance of an interFoam run, at every time step, from the
// function objects the case writer adds (alphaBounds, waterVolume, atmosphereOutflow; case_writer.cpp).
//
// The balance counts the water that leaves over the open top: V(t) + Q(t) = V(0), where V is the water volume
// in the mesh (volIntegrate of alpha.water) and Q the outflow through the atmosphere patch, the time integral of
// the summed alpha flux there (the flux the solver advanced alpha with: case_writer.hpp, alphaFluxOf). A rate is
// integrated with each step's own deltaT (the difference of consecutive times), as interFoam's Euler step uses
// it; isoAdvector's volumes per step are summed. The walls carry no flux, so what is left, |V + Q - V(0)| / V(0),
// is the solver's own conservation error.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

namespace mpsv::foam {

struct AlphaBounds {
  double min = 0.0, max = 0.0;  // over every time step
  double min_time = 0.0, max_time = 0.0;
  long steps = 0;  // time steps checked
  // max(-min, max - 1): how far alpha left [0, 1] (0 when it stayed inside).
  double overshoot() const;
  nlohmann::json toJson() const;
};

// nullopt when the case has no alphaBounds output (a case written without that function object).
std::optional<AlphaBounds> readAlphaBounds(const std::filesystem::path& case_dir);

struct WaterBalance {
  // Per unit width [m2] (the function objects' m3 divided by the mesh depth).
  double initial = 0.0;  // V(0), from the initial fields
  double final_volume = 0.0;
  double outflow = 0.0;           // Q at the end: water that left through the atmosphere patch
  double inflow = 0.0;            // steps with a net inflow, integrated (inletOutlet lets in air only: expect 0)
  double max_error = 0.0;         // max over steps of |V + Q - V(0)| / V(0)
  double final_error = 0.0;       // the same at the end (signed: negative is water lost unaccounted)
  double outflow_fraction = 0.0;  // Q(t_end) / V(0)
  double max_change = 0.0;        // max over steps of |V - V(0)| / V(0): the water in the mesh alone
  long steps = 0;
  nlohmann::json toJson() const;
};

// `initial_volume` per unit width (series.csv's first fluid_volume, from the initial fields); nullopt when the
// case has no waterVolume or atmosphereOutflow output. `flux_is_volume_per_step`: the outflow file holds each
// step's volume (isoAdvector's dVf_), not a rate (MULES' alphaPhi0.water).
std::optional<WaterBalance> readWaterBalance(const std::filesystem::path& case_dir, double initial_volume,
                                             double depth, bool flux_is_volume_per_step = false);

}  // namespace mpsv::foam
