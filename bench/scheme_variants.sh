# The MPS scheme variants the scheme benchmarks run (bench/schemes.sh, bench/schemes_impact.sh), sourced by
# both: the source study's standard scheme, each entry as "name|--set assignments" changing only the named parts,
# and the loop that runs them.
standard_effects='scene.effects=["gravity","viscosity","collision","surface_pnd","pressure","lost_particles"]'
standard="mps.pressure_source.scheme=pnd mps.pressure_gradient.scheme=min mps.laplacian.scheme=standard mps.surface_condition.scheme=particle_centres mps.pressure.compressibility=0.45e-9 mps.pressure.compressibility_term=damping $standard_effects"
# The compressibility as an equation of state, 1e-6 1/Pa: a sound speed of 32 m/s, about ten times the impact scene's
# fastest flow as weakly compressible SPH chooses it (Monaghan 1994); particle shifting as an added effect.
equation_of_state="mps.pressure.compressibility=1e-6 mps.pressure.compressibility_term=equation_of_state"
shifting='scene.effects=["gravity","viscosity","collision","surface_pnd","pressure","particle_shifting","lost_particles"]'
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
  "HS+ECS_lat+EOS|mps.pressure_source.scheme=hs_ecs_lattice $equation_of_state"
  "HS+ECS_lat+shift|mps.pressure_source.scheme=hs_ecs_lattice $shifting"
  "HS+ECS_lat+EOS+shift|mps.pressure_source.scheme=hs_ecs_lattice $equation_of_state $shifting"
  "HS+ECS_lat+EOS+shift+l0/2|mps.pressure_source.scheme=hs_ecs_lattice $equation_of_state $shifting mps.surface_condition.scheme=half_spacing_out"
)

# Runs one interFoam reference (unless OUT/foam holds a finished one) and then every variant, all in this run: for
# each, `mpsverify mps` at l0 and `mpsverify compare` against the reference into OUT/<name>, then
# `report_row DIR NAME BASE` prints its row (BASE: the standard scheme's wall time, empty for the standard itself).
# The caller sets bin, scene, out, threads, l0, cell and the arrays foam_args, mps_args and compare_args, and
# defines report_row. ONLY, when set, names the variants to run (space-separated; the first run gives the base of the
# wall-time ratios, so name the standard first).
run_scheme_variants() {
  mkdir -p "$out"
  if [ ! -f "$out/foam/run.json" ]; then
    "$bin" foam "$scene" --out "$out/foam" --force --quiet "${foam_args[@]}" --set foam.cell="$cell" \
      > "$out/foam.log" 2>&1 || { echo "interFoam run failed: $out/foam.log"; exit 1; }
  fi
  local base="" entry name sets dir s
  for entry in "${schemes[@]}"; do
    name=${entry%%|*}
    if [ -n "${ONLY:-}" ] && [[ " $ONLY " != *" $name "* ]]; then continue; fi
    sets=""
    for s in $standard ${entry#*|}; do sets="$sets --set $s"; done
    dir="$out/$(echo "$name" | tr '+/' '__')"
    # shellcheck disable=SC2086
    OMP_DYNAMIC=false OMP_NUM_THREADS=$threads "$bin" mps "$scene" --out "$dir" --force --quiet --set mps.l0="$l0" \
      "${mps_args[@]}" $sets > "$dir.log" 2>&1
    "$bin" compare --scene "$scene" --mps "$dir" --foam "$out/foam" --out "$dir.compare" --force "${compare_args[@]}" \
      > "$dir.compare.log" 2>&1
    report_row "$dir" "$name" "$base"
    [ -n "$base" ] || base=$(/usr/bin/python3 -c "import json;print(json.load(open('$dir/run.json'))['wall_seconds'])")
  done
}
