# The MPS scheme variants the scheme benchmarks run (bench/schemes.sh, bench/schemes_impact.sh), sourced by
# both: the source study's standard scheme, and each entry as "name|--set assignments" changing only the named parts.
standard="mps.pressure_source.scheme=pnd mps.pressure_gradient.scheme=min mps.laplacian.scheme=standard mps.surface_condition.scheme=particle_centres"
schemes=(
  "standard|"
  "HL|mps.laplacian.scheme=hl"
  "HS|mps.pressure_source.scheme=hs"
  "HS+ECS|mps.pressure_source.scheme=hs_ecs"
  "HS+ECS_lattice|mps.pressure_source.scheme=hs_ecs_lattice"
  "HS+ECS+HL|mps.pressure_source.scheme=hs_ecs mps.laplacian.scheme=hl"
  "CMPS|mps.pressure_gradient.scheme=cmps"
  "mixed|mps.pressure_source.scheme=mixed"
  "HS+ECS+HL+CMPS|mps.pressure_source.scheme=hs_ecs mps.laplacian.scheme=hl mps.pressure_gradient.scheme=cmps"
  "surface_l0/2|mps.surface_condition.scheme=half_spacing_out"
  "HS+ECS_lat+l0/2|mps.pressure_source.scheme=hs_ecs_lattice mps.surface_condition.scheme=half_spacing_out"
)
