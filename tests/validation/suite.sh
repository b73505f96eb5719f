# The validation ladder (issue 8), sourced by bin/validate for --quick, --standard, --studies, --full:
# each case over resolutions (and model choices where they matter), every run in
# $out/<case>/<label>/case with its figures in $out/<case>/<label>/metrics.json, then
# tests/validation/report.py writes $out/report.md with the tables and the speed-versus-error
# plots. A run whose metrics.json exists is not run again (delete it to redo).
#   quick     CI: coarse, short; the error bounds checked are the quick ones (below)
#   standard  a workstation evening: the targets at the tutorials' resolutions (standardRuns)
#   studies   the studies beside them (studyRuns), in the same folder as standard
#   full      both and the paper's resolutions; long (days on 2 cores): see docs/validation.md
# SPH_VALIDATION_ONLY=CASE,CASE (bin/validate --only) runs only those cases (names as in the
# report: damBreak3D, regularWaves2D-models, ...), or CASE/LABEL only that run; the report
# covers every run in $out.

threads="${SPH_VALIDATION_THREADS:-$(nproc)}"
suiteFailed=0
suiteRuns=""  # every CASE/LABEL of the level, for onlyUnknown

# onlyUnknown: an --only CASE/LABEL that no run of the level has is an error, with the labels
# the level has for that CASE.
onlyUnknown() {
  local o r labels bad=0
  for o in ${SPH_VALIDATION_ONLY//,/ }; do
    [[ "$o" == */* ]] || continue
    [[ " $suiteRuns " == *" $o "* ]] && continue
    labels=""
    for r in $suiteRuns; do [ "${r%%/*}" = "${o%%/*}" ] && labels="$labels ${r#*/}"; done
    echo "bin/validate: --only: the $level level has no run '$o'; labels of ${o%%/*}:${labels:- none}" >&2
    bad=1
  done
  return $bad
}

# setModels VISCOSITY DIFFUSION CORRECTION TURBULENCE: the scheme of constant/sphProperties.
setModels() {
  local f=constant/sphProperties
  sed -i '/^viscosity/,/^}/{/alpha/d}' $f
  if [ "$1" = laminar ]; then
    sed -i '/^viscosity/,/^}/s/^ *type .*/    type        laminar;/' $f
  else  # artificial, Monaghan's alpha 0.01
    sed -i '/^viscosity/,/^}/s/^ *type .*/    type        artificial;\n    alpha       0.01;/' $f
  fi
  sed -i "/^densityDiffusion/,/^}/s/^ *type .*/    type        $2;/" $f
  sed -i '/^kernelCorrection/d;/^turbulence/d' $f
  [ "$3" = none ] || echo "kernelCorrection $3;" >> $f
  [ "$4" = none ] || echo "turbulence $4;" >> $f
}

# setWindow FROM TO: the regular waves' analysis window (the tutorial's reflection and gauges, 10-20 s).
setWindow() { sed -i "s/window          (10 20);/window          ($1 $2);/" system/controlDict; }
# setCfl CFL: the tutorial's cflNumber replaced. setWalls dfp: the modified DBC with
# densityFromPressure yes (the column beside a vertical wall free, docs/departures.md); ghost:
# ghostNodeDBC (docs/boundaries.md); paper: as is.
setCfl() {
  sed -i "s/^\(    cflNumber  *\)[0-9.]*;/\1$1;/" constant/sphProperties
  grep -q "^    cflNumber  *$1;" constant/sphProperties || { echo "setCfl: no cflNumber in constant/sphProperties" >&2; return 1; }
}
# setViscosity laminar|artificial: the laminar term of Eq. 12 (nu of physicalProperties), or
# Monaghan's artificial viscosity with alpha 0.01, in place of the tutorial's.
setViscosity() {
  local f=constant/sphProperties
  case $1 in
    laminar) sed -i '/^viscosity/,/^}/{/^ *alpha /d;s/^\( *type  *\)[a-z]*;/\1laminar;/}' $f ;;
    artificial) sed -i '/^viscosity/,/^}/{/^ *alpha /d;s/^\( *type  *\)[a-z]*;\(.*\)/\1artificial;\2\n    alpha       0.01;/}' $f ;;
    *) echo "setViscosity: laminar or artificial, not '$1'" >&2; return 1 ;;
  esac
}
setCylinderOnBed() {  # the cylinder standing on the bed (point1 at z = 0), the tutorial's until session 14
  sed -i 's/^\(        point1  *\)(6.6 2.5 [-0-9.]*);/\1(6.6 2.5 0);/' system/setupDict
}
# setPeriodicSides: the cylinder basin periodic across y (one period, 5 m, as the paper's §2.3.4
# lateral boundaries) instead of its side walls; with the cylinder on the centre line the images
# are those the walls make, so linear theory is the same; the walls' own effects go.
setPeriodicSides() {
  local f=system/setupDict
  sed -i '/^domain/,/^}/{s/^\(    min ([-0-9.]*\) [-0-9.]*/\1 0/; s/^\(    max ([0-9.]*\) [0-9.]*/\1 5/}' $f
  sed -i '0,/^        open    (zMax);/s//        open    (yMin yMax zMax);/' $f
  grep -q "^    max ([0-9.]* 5 [0-9.]*);" $f && grep -q "open    (yMin yMax zMax);" $f ||
    { echo "setPeriodicSides: the basin's domain or walls were not found in $f" >&2; return 1; }
  echo "periodic        (y);" >> constant/sphProperties
}
# setCylinderLayers, setCylinderHCoef: the basin's wall layers and h (cylinderBasin.sh.inc)
. "$(dirname "${BASH_SOURCE[0]}")/cylinderBasin.sh.inc"
# setMinWallDistance M: fluid kept M dx from every boundary particle (setupDict, docs/geometry.md)
setMinWallDistance() {
  sed -i "s/^depth .*/&\nminWallDistance $1;/" system/setupDict
  grep -q "^minWallDistance $1;" system/setupDict || { echo "setMinWallDistance: no depth entry in system/setupDict" >&2; return 1; }
}
# setCylinderRelax B|lattice: the tutorial's relaxed start beside the cylinder with band B [m], or
# none (the lattice cut by its face, every run before session 30; docs/geometry.md)
setCylinderRelax() {
  grep -q "^        relaxFluid " system/setupDict || { echo "setCylinderRelax: no relaxFluid in system/setupDict" >&2; return 1; }
  if [ "$1" = lattice ]; then
    sed -i "/^        relaxFluid /d" system/setupDict
  else
    sed -i "s/^\(        relaxFluid  *{ band \)[0-9.]*;/\1$1;/" system/setupDict
    grep -q "^        relaxFluid  *{ band $1;" system/setupDict || { echo "setCylinderRelax: band not set" >&2; return 1; }
  fi
}
# setCylinderFluidLayers N: the fluid within N dx of the cylinder in rings about it (docs/geometry.md)
setCylinderFluidLayers() {
  sed -i "s/^\(        radius  0.23;\)/\1\n        fluidLayers $1;/" system/setupDict
  grep -q "^        fluidLayers $1;" system/setupDict || { echo "setCylinderFluidLayers: no cylinder radius in system/setupDict" >&2; return 1; }
}
# setDelta D: the density diffusion's coefficient (the tutorial's type kept)
setDelta() {
  sed -i "/^densityDiffusion/,/^}/s/^\(    delta  *\)[0-9.]*;/\1$1;/" constant/sphProperties
  sed -n '/^densityDiffusion/,/^}/p' constant/sphProperties | grep -q "^    delta  *$1;" ||
    { echo "setDelta: no delta in constant/sphProperties' densityDiffusion" >&2; return 1; }
}
setWalls() {
  case $1 in
    paper) ;;
    dfp) sed -i 's/^    beta  *0.7;/    beta        0.7;\n    densityFromPressure yes;/' constant/sphProperties ;;
    ghost) sed -i 's/^\(    type  *\)modifiedDBC;/\1ghostNodeDBC;/; /^    beta  *[0-9.]*;/d' constant/sphProperties ;;
    *) echo "setWalls: paper, dfp or ghost, not '$1'" >&2; return 1 ;;
  esac
}

# run CASE LABEL TUTORIAL COMMAND...: a fresh copy of the tutorial, the commands (setKey ...,
# setModels ...) applied in it, setupCase and the solver on $threads threads, the run's cost
# and stability figures. Leaves the shell in the case folder; returns 1 if nothing to do. A run
# stopped before its end time (Ctrl-C, SIGTERM, a kill) gets no metrics.json; the next bin/validate
# goes on from its last time folder (startFrom latestTime), each sitting's log kept as .partN.
stoppedEarly() {  # LOG: the solver stopped on a signal or was killed (neither finished nor failed)
  grep -q "(stopped by signal)" "$1" || ! grep -q "Finished in\|FATAL ERROR" "$1"
}
run() {
  local name=$1 label=$2 tut=$3 dir="$out/$1/$2"
  shift 3
  suiteRuns="$suiteRuns $name/$label"
  [ -z "${suiteDry:-}" ] || return 1
  if [ -n "${SPH_VALIDATION_ONLY:-}" ] && [[ ",$SPH_VALIDATION_ONLY," != *",$name,"* ]] &&
    [[ ",$SPH_VALIDATION_ONLY," != *",$name/$label,"* ]]; then
    return 1
  fi
  if [ -f "$dir/metrics.json" ]; then
    echo "validate: $name/$label done before (delete $dir/metrics.json to redo)"
    return 1
  fi
  if [ -f "$dir/case/log.wcsphSolver" ] && stoppedEarly "$dir/case/log.wcsphSolver"; then  # go on
    cd "$dir/case" || exit 1
    local part=1
    while [ -f "log.wcsphSolver.part$part" ]; do part=$((part + 1)); done
    mv log.wcsphSolver "log.wcsphSolver.part$part"
    echo "validate: $name/$label resumed from t = $(ls -d [0-9]* | sort -g | tail -1) ($(date +%H:%M:%S))"
  else
    rm -rf "$dir"
    mkdir -p "$dir"
    cp -r "$root/tutorials/$tut" "$dir/case"
    cd "$dir/case" || exit 1
    local op
    for op in "$@"; do
      eval "$op" || { echo "validate: $name/$label: the edit '$op' failed; nothing run" >&2; suiteFailed=1; return 1; }
    done
    [ -z "${suiteEditsOnly:-}" ] || return 1  # tests/regression/validationEdits.sh: the edits only
    echo "validate: $name/$label ($(date +%H:%M:%S))"
    setupCase > log.setupCase 2>&1 || { tail -3 log.setupCase; suiteFailed=1; }
  fi
  OMP_NUM_THREADS=$threads wcsphSolver > log.wcsphSolver 2>&1 || { tail -3 log.wcsphSolver; suiteFailed=1; }
  if stoppedEarly log.wcsphSolver; then
    echo "validate: $name/$label stopped before its end time; bin/validate again goes on from its last time folder"
    suiteFailed=1
    return 1
  fi
  $PY "$checks/runSummary.py" . --every 4 --json ../metrics.json > ../summary.txt
  $PY - ../metrics.json "$name" "$label" "$(sed -n 's/^dx *\([0-9.e-]*\);.*/\1/p' system/setupDict)" \
    "$(grep -m1 '^Scheme:' log.wcsphSolver | sed 's/^Scheme: //')" <<'P'
import sys
sys.path.insert(0, __import__("os").environ["checks"])
import metrics
metrics.save(sys.argv[1], case=sys.argv[2], label=sys.argv[3], dx=float(sys.argv[4]), scheme=sys.argv[5])
P
  return 0
}

# check COMMAND...: a check script's verdict counts against the suite (quick bounds in CI).
check() { "$@" >> ../check.txt 2>&1 || { tail -5 ../check.txt; suiteFailed=1; }; }

hydrostaticLadder() {  # DX END...
  local end=$1
  shift
  for dx in "$@"; do
    run hydrostaticTank2D "dx$dx-${end}s" hydrostaticTank2D "setKey system/setupDict dx $dx" \
      "setKey system/controlDict endTime $end" "setKey system/controlDict writeInterval $end" || continue
    check $PY "$checks/hydrostatic.py" . 0.4 --xmax 1 --json ../metrics.json $hydrostaticTol
  done
}

damBreakLadder() {  # DX...
  for dx in "$@"; do
    run damBreak2D "dx$dx" damBreak2D "setKey system/setupDict dx $dx" "setKey system/controlDict endTime 0.7" \
      "setKey system/controlDict writeInterval 0.01" || continue
    check $PY "$checks/damBreakFront.py" . --a 1 --length 4 --tol "$frontTol" --json ../metrics.json --plot ../front.png
  done
}

lobovskyLadder() {  # DX...
  for dx in "$@"; do
    run damBreakLobovsky2D "dx$dx" damBreakLobovsky2D "setKey system/setupDict dx $dx" \
      "setKey system/controlDict endTime 1.1" "setKey system/controlDict writeInterval 0.1" || continue
    check $PY "$checks/lobovsky.py" . --json ../metrics.json --plot ../pressure.png $lobovskyTol
  done
}

wavesLadder() {  # END DX...: regular waves, window from 8 s (quick) or 10 s to END
  local end=$1 from=10
  shift
  [ "$end" -lt 20 ] && from=8
  for dx in "$@"; do
    run regularWaves2D "dx$dx-${end}s" regularWaves2D "setKey system/setupDict dx $dx" \
      "setKey system/controlDict endTime $end" "setWindow $from $end" ||
      continue
    check $PY "$checks/regularWaves.py" . --json ../metrics.json $wavesTol
  done
}

wavesModels() {  # DX END: the models' table of issue 6 (error and cost with each switched on)
  local dx=$1 end=$2 v
  for v in "artificial Fourtakas none none" "laminar Fourtakas none none" "laminar Antuono none none" \
    "laminar Fourtakas CSPM none" "laminar none CSPM none" "laminar Fourtakas none SPS" "laminar none CSPM SPS" "laminar Fourtakas CSPM SPS"; do
    set -- $v
    run regularWaves2D-models "dx$dx-$1-$2-$3-$4" regularWaves2D "setKey system/setupDict dx $dx" \
      "setKey system/controlDict endTime $end" "setModels $v" || continue
    check $PY "$checks/regularWaves.py" . --json ../metrics.json $wavesTol
  done
}

wavesDissipation() {  # DX END: where the height goes (docs/waves.md): one change each from the tutorial
  local dx=$1 end=$2 f=constant/sphProperties label op
  for label in delta0.05 delta0.02 nu0 cfl0.1 hCoef1.5; do
    case $label in
      delta0.05) op="sed -i 's/^    delta  *0.1;/    delta       0.05;/' $f" ;;
      delta0.02) op="sed -i 's/^    delta  *0.1;/    delta       0.02;/' $f" ;;
      nu0) op="setKey constant/physicalProperties nu 0" ;;
      cfl0.1) op="setCfl 0.1" ;;
      hCoef1.5) op="setKey $f hCoef 1.5" ;;  # the kernel before session 6
    esac
    run regularWaves2D-dissipation "dx$dx-$label" regularWaves2D "setKey system/setupDict dx $dx" \
      "setKey system/controlDict endTime $end" "$op" || continue
    check $PY "$checks/regularWaves.py" . --json ../metrics.json $wavesTol
  done
}

wavesNoAbsorption() {  # DX END: the paddle's active absorption off, for K_R's contrast (issue 6); the
  # reflection window is 10 s to END, as wavesLadder's run to END with it on (a wave re-reflected
  # by the paddle reaches x = 4 m after about 20 s)
  run regularWaves2D-dissipation "dx$1-noAbsorption-${2}s" regularWaves2D "setKey system/setupDict dx $1" \
    "setKey system/controlDict endTime $2" "setWindow 10 $2" \
    "sed -i 's/activeAbsorption yes;/activeAbsorption no; /' constant/waveProperties" || return 0
  check $PY "$checks/regularWaves.py" . --json ../metrics.json $wavesTol
}

wavesPeer() {  # DX CFL END: issue 6's peer, interFoam (557 s for 12 s on 2 processes; heights within
  # 2 % at x = 2-6 m before reflections): the tutorial at DX with cflNumber CFL, run to END; the
  # figures to 12 s (heights at 2-6 m, wall time at t = 12 s) join those to END as *At12
  run regularWaves2D-peer "dx$1-cfl$2-${3}s" regularWaves2D "setKey system/setupDict dx $1" \
    "setKey system/controlDict endTime $3" "setWindow 10 $3" \
    "setCfl $2" || return 0
  check $PY "$checks/regularWaves.py" . --json ../metrics.json $wavesTol
  $PY "$checks/regularWaves.py" . --t1 12 --xmax 6 --json ../to12.json > ../check12.txt 2>&1
  $PY "$checks/runSummary.py" . --wall-at 12 --json ../metrics.json > /dev/null
  $PY - ../metrics.json ../to12.json <<'P'
import json, sys
sys.path.insert(0, __import__("os").environ["checks"])
import metrics
t12 = json.load(open(sys.argv[2]))
metrics.save(sys.argv[1], heightErrorMaxAt12=t12["heightErrorMax"], heightErrorMeanAt12=t12["heightErrorMean"])
P
}

# cylinderCase A|B: the case's wave height H and cylinderForce.py's bound (A: 10 %; B: reported).
cylinderCase() {
  H=0.06 tol="--tol 0.1"
  [ "$1" = B ] && H=0.10 tol=""
  return 0
}

cylinderCases() {  # DX CFL CASE...: the paper's §6, A (H = 6 cm; force and moment within 10 %) and
  # B (10 cm), cflNumber CFL (0.2 leaves the label as it was; the tutorial's is 0.4). cylinderVisc=artificial
  # before it: Monaghan's alpha 0.01 instead of the tutorial's laminar viscosity (the tutorial's
  # until session 13, so the runs before then are the -artificial ones). cylinderFoot=onBed: the
  # cylinder standing on the bed instead of through it (the tutorial's until session 14: every
  # run before then is an -onBed one). cylinderWalls=dfp: densityFromPressure walls, which let the
  # fluid beside a vertical wall (here the cylinder's face) rise and fall (docs/departures.md).
  # cylinderCorrection=D: the CSPM kernel correction (Eq. 3-4) with minDeterminant D; =CSPM or
  # =symmetricCSPM: that correction with its default thresholds (docs/models.md); =region: CSPM
  # with its default thresholds only in a box 0.6 m either side of the cylinder's axis.
  # cylinderEmpty=yes: the same basin without the cylinder (its loads objects dropped, a gauge on
  # its axis added), label -noCylinder: the wave that would reach the axis, and the run with the
  # cylinder (the same label without -noCylinder, if it exists) against it (emptyBasin.py).
  # cylinderPrecision=double: the pair loop in double precision (label -double): in the periodic
  # flume float round-off seeds a transverse particle noise that takes the wave's height
  # (docs/validation.md, session 26). cylinderSides=periodic: the basin periodic across y instead
  # of its side walls (label -periodic; setPeriodicSides). cylinderHCoef=C: h = C dx instead of the
  # tutorial's 2.5 dx, with walls as thick as the support (label -hC; setCylinderHCoef): in the 2D
  # flume the wave's loss per wavelength depends on h/dx far more than on dx (docs/validation.md,
  # session 27). cylinderLayers=N: N wall layers instead of the support's (label -layersN).
  # cylinderMinWall=M: setupDict's minWallDistance M (label -mwM): at h = 2.5 dx the
  # fluid laid 0.75-0.95 dx from the cylinder's particles lets fluid into it (session 29).
  # cylinderDelta=D: the Fourtakas coefficient D instead of 0.02 (label -deltaD; session 28).
  # cylinderMaxDt=S: controlDict's maxDeltaT S s instead of 0.002 (label -maxDtS): at h = 2.5 dx
  # the cap, not the CFL, sets the step (session 33).
  # Until session 33 the tutorial was h = 1.5 dx, 2 wall layers, delta 0.1 and maxDeltaT 0.001 s:
  # a run labelled before session 34 is made now with cylinderHCoef=1.5 cylinderLayers=2
  # cylinderDelta=0.1 cylinderMaxDt=0.001 added (-h1.5-layers2-delta0.1-maxDt0.001 in the label;
  # only the domain box differs, and no fluid left it).
  # cylinderFluidLayers=N: the fluid within N dx of the cylinder laid in rings about it
  # (setupDict's fluidLayers, docs/geometry.md), not the lattice cut by its face (label -fluidLayersN).
  # cylinderRelax=lattice: no relaxed start beside the cylinder (label -lattice: the tutorial
  # until session 30); =B: the relaxed band B m wide instead of the tutorial's 0.4 (label -relaxB).
  local dx=$1 cfl=$2 c H tol label ops=() corrLabel=""
  shift 2
  [ "${cylinderVisc:-laminar}" = laminar ] || ops=("setViscosity $cylinderVisc")
  [ "${cylinderFoot:-}" = onBed ] && ops+=(setCylinderOnBed)
  [ "${cylinderWalls:-paper}" = paper ] || ops+=("setWalls $cylinderWalls")
  case "${cylinderCorrection:-}" in
    "") ;;
    CSPM | symmetricCSPM)
      ops+=("echo 'kernelCorrection $cylinderCorrection;' >> constant/sphProperties") corrLabel=-$cylinderCorrection ;;
    region)
      ops+=("echo 'kernelCorrection { type CSPM; region { min (6.0 1.9 -1); max (7.2 3.1 2); } }' >> constant/sphProperties")
      corrLabel=-cspmRegion ;;
    *)
      ops+=("echo 'kernelCorrection { type CSPM; minDeterminant $cylinderCorrection; }' >> constant/sphProperties")
      corrLabel=-cspm$cylinderCorrection ;;
  esac
  [ "${cylinderPrecision:-single}" = single ] || ops+=("echo 'precision $cylinderPrecision;' >> constant/sphProperties")
  if [ -n "${cylinderHCoef:-}" ]; then
    [[ "$cylinderHCoef" =~ ^[0-9]*\.?[0-9]+$ ]] || { echo "cylinderHCoef: a positive number, not '$cylinderHCoef'" >&2; suiteFailed=1; return 1; }
    ops+=("setCylinderHCoef $cylinderHCoef ${cylinderLayers:-}")
  fi
  if [ -n "${cylinderLayers:-}" ]; then
    [[ "$cylinderLayers" =~ ^[1-9]$ ]] || { echo "cylinderLayers: 1 to 9 wall layers, not '$cylinderLayers'" >&2; suiteFailed=1; return 1; }
    [ -n "${cylinderHCoef:-}" ] || ops+=("setCylinderLayers $cylinderLayers")
  fi
  if [ -n "${cylinderMinWall:-}" ]; then
    [[ "$cylinderMinWall" =~ ^0?\.[0-9]+$ ]] || { echo "cylinderMinWall: a fraction of dx, not '$cylinderMinWall'" >&2; suiteFailed=1; return 1; }
    ops+=("setMinWallDistance $cylinderMinWall")
  fi
  if [ -n "${cylinderDelta:-}" ]; then
    [[ "$cylinderDelta" =~ ^[0-9]*\.?[0-9]+$ ]] || { echo "cylinderDelta: a positive number, not '$cylinderDelta'" >&2; suiteFailed=1; return 1; }
    ops+=("setDelta $cylinderDelta")
  fi
  if [ -n "${cylinderMaxDt:-}" ]; then
    [[ "$cylinderMaxDt" =~ ^0?\.[0-9]+$ ]] || { echo "cylinderMaxDt: a time step in s below 1, not '$cylinderMaxDt'" >&2; suiteFailed=1; return 1; }
    ops+=("setKey system/controlDict maxDeltaT $cylinderMaxDt")
  fi
  if [ -n "${cylinderFluidLayers:-}" ]; then
    [[ "$cylinderFluidLayers" =~ ^[1-6]$ ]] || { echo "cylinderFluidLayers: 1 to 6, not '$cylinderFluidLayers'" >&2; suiteFailed=1; return 1; }
    ops+=("setCylinderFluidLayers $cylinderFluidLayers")
  fi
  case "${cylinderRelax:-}" in
    "") ;;
    lattice) ops+=("setCylinderRelax lattice") ;;
    *)
      [[ "$cylinderRelax" =~ ^[0-9]*\.?[0-9]+$ ]] || { echo "cylinderRelax: lattice or a band [m], not '$cylinderRelax'" >&2; suiteFailed=1; return 1; }
      ops+=("setCylinderRelax $cylinderRelax") ;;
  esac
  case "${cylinderSides:-walls}" in
    walls) ;;
    periodic) ops+=(setPeriodicSides) ;;
    *) echo "cylinderSides: walls or periodic, not '$cylinderSides'" >&2; suiteFailed=1; return 1 ;;
  esac
  if [ "${cylinderEmpty:-}" = yes ]; then
    ops+=("perl -0pi -e 's/    cylinder[^\\n]*\\n    \\{.*?\\n    \\}[^\\n]*\\n//s' system/setupDict"
      "perl -0pi -e 's/    (cylinder|cylinderPressure|facePressure) [^\\n]*\\n    \\{.*?\\n    \\}\\n//sg' system/controlDict"
      "sed -i 's/^\\(        gauges          ((4 2.5)\\)/\\1 (6.6 2.5)/' system/controlDict")
  fi
  for c in "$@"; do
    cylinderCase "$c"
    label=case$c-dx$dx
    [ "$cfl" = 0.2 ] || label=$label-cfl$cfl
    [ "${cylinderVisc:-laminar}" = laminar ] || label=$label-$cylinderVisc
    [ "${cylinderFoot:-}" = onBed ] && label=$label-onBed
    [ "${cylinderWalls:-paper}" = paper ] || label=$label-$cylinderWalls
    label=$label$corrLabel
    [ "${cylinderPrecision:-single}" = single ] || label=$label-$cylinderPrecision
    [ "${cylinderSides:-walls}" = walls ] || label=$label-periodic
    [ -z "${cylinderHCoef:-}" ] || label=$label-h$cylinderHCoef
    [ -z "${cylinderLayers:-}" ] || label=$label-layers$cylinderLayers
    [ -z "${cylinderMinWall:-}" ] || label=$label-mw$cylinderMinWall
    [ -z "${cylinderDelta:-}" ] || label=$label-delta$cylinderDelta
    [ -z "${cylinderMaxDt:-}" ] || label=$label-maxDt$cylinderMaxDt
    [ -z "${cylinderFluidLayers:-}" ] || label=$label-fluidLayers$cylinderFluidLayers
    case "${cylinderRelax:-}" in "") ;; lattice) label=$label-lattice ;; *) label=$label-relax$cylinderRelax ;; esac
    [ "${cylinderEmpty:-}" = yes ] && label=$label-noCylinder
    run verticalCylinder3D "$label" verticalCylinder3D "setKey system/setupDict dx $dx" \
      "setKey system/controlDict endTime 13" "sed -i 's/^\(        height  *\)[0-9.]*;/\1$H;/' constant/waveProperties" \
      "setCfl $cfl" "${ops[@]}" || continue
    if [ "${cylinderEmpty:-}" = yes ]; then
      local withDir="$out/verticalCylinder3D/${label%-noCylinder}/case" with=()
      [ ! -d "$withDir/postProcessing/cylinder" ] || with=(--cylinder "$withDir")
      check $PY "$checks/emptyBasin.py" . --H $H --window 9 13 "${with[@]}" --json ../metrics.json
      check $PY "$checks/incidentKinematics.py" . --H $H  # x = 4 m, with no scattered waves
      check $PY "$checks/incidentKinematics.py" . --H $H --level meanLevel  # eta from the volume gauge
      continue
    fi
    check $PY "$checks/cylinderForce.py" . --H $H --window 9 13 --json ../metrics.json $tol
    # the paper's measure (§6): the pressure integrated over the face (reported, not bounded)
    if [ -d postProcessing/cylinderPressure ]; then
      check $PY "$checks/cylinderForce.py" . --H $H --window 9 13 --name cylinderPressure --prefix surface \
        --json ../metrics.json
    fi
    # p and u_x per height under the x = 4 m gauge before the scattered waves return (reported)
    [ ! -d postProcessing/incidentWave ] || check $PY "$checks/incidentKinematics.py" . --H $H
  done
}

cylinderHalf() {  # DX CFL WALL CASE...: the cylinder at a finer DX for case A's cost: the basin's
  # half y <= 2.5 m, with a wall on the symmetry plane through the axis (the force and moment on
  # the half-cylinder doubled), cflNumber CFL; the gauges on the plane moved to y = 2.4 m. A DX
  # that divides the depth 0.5 m and the half width 2.5 m (0.5/14, 0.05) keeps the lattice
  # square (fluid boxes are fitted to their sides, docs/geometry.md). WALL: paper (the
  # modified DBC as the paper) or dfp (densityFromPressure yes). With the paper's walls the
  # fluid column beside a vertical wall is pinned (docs/departures.md), so the symmetry wall is
  # not a symmetry plane; dfp frees it.
  # ghost (ghostNodeDBC) frees it too (docs/boundaries.md: the standing wave's wall column 1.00
  # of the centre's with laminar viscosity).
  # The cylinder comes first in setupDict, so that the wall keeps its particles inside it: else
  # the fluid leaks through the seam where the cylinder meets the symmetry wall. Artificial
  # viscosity (alpha 0.01) and the cylinder on the bed, as these runs were made (session 11),
  # unless cylinderVisc=laminar and cylinderFoot=throughBed (the tutorial's now) come before it;
  # they add -laminar and -throughBed to the label.
  local dx=$1 cfl=$2 wall=$3 c H tol f=system/setupDict label foot=(setCylinderOnBed)
  shift 3
  [ "${cylinderFoot:-onBed}" = onBed ] || foot=()
  for c in "$@"; do
    cylinderCase "$c"
    label=case$c-dx$dx-cfl$cfl-$wall
    [ "${cylinderVisc:-artificial}" = artificial ] || label=$label-$cylinderVisc
    [ "${cylinderFoot:-onBed}" = onBed ] || label=$label-$cylinderFoot
    run verticalCylinder3D-half "$label" verticalCylinder3D "setKey $f dx $dx" \
      "sed -i 's/(12.1 5.3 1.5)/(12.1 2.8 1.5)/; s/(12 5 0.8)/(12 2.5 0.8)/; s/(0.2 5 0.8)/(0.2 2.5 0.8)/' $f" \
      "sed -i 's/(12 5 \$depth)/(12 2.5 \$depth)/' $f" "sed -i 's/ 2.5) (/ 2.4) (/g' system/controlDict" \
      "grep -q '(12.1 2.8 1.5)' $f && grep -q '(0.2 2.5 0.8)' $f && grep -q '(12 2.5 \$depth)' $f" \
      "perl -0pi -e 's/(geometry\n\{\n)(.*?)(    cylinder[^\n]*\n    \{.*?\n    \}\n)/\$1\$3\$2/s' $f" \
      "setKey system/controlDict endTime 13" "sed -i 's/^\(        height  *\)[0-9.]*;/\1$H;/' constant/waveProperties" \
      "setCfl $cfl" "setWalls $wall" "setViscosity ${cylinderVisc:-artificial}" "${foot[@]}" || continue
    check $PY "$checks/cylinderForce.py" . --H $H --window 9 13 --factor 2 --json ../metrics.json $tol
  done
}

breakwaterCases() {  # DX [CFL [WALL]]: the paper's §5 basin with and without the breakwater
  # (reflection, diffraction); cflNumber CFL (default the tutorial's 0.2) and WALL dfp
  # (densityFromPressure yes: the column beside the side walls free, docs/departures.md) join
  # the label when given
  local dx=$1 label=dx$1 ops=()
  [ -z "${2:-}" ] || label=$label-cfl$2 ops=("setCfl $2")
  [ "${3:-}" != dfp ] || label=$label-dfp ops+=("setWalls dfp")
  run verticalBreakwater3D-without "$label" verticalBreakwater3D "setKey system/setupDict dx $dx" \
    "setKey system/controlDict endTime 19" "sed -i '/^    breakwater /,/^    }/d' system/setupDict" \
    "sed -i '/^    breakwater\$/,/^    }/d' system/controlDict" "${ops[@]}" &&
    check $PY "$checks/runSummary.py" . --stable --json ../metrics.json
  run verticalBreakwater3D "$label" verticalBreakwater3D "setKey system/setupDict dx $dx" \
    "setKey system/controlDict endTime 19" "${ops[@]}" || return 0
  check $PY "$checks/breakwater.py" . "../../../verticalBreakwater3D-without/$label/case" --window 13 19 --json ../metrics.json \
    --plot ../gauges.png
}

basin3D() {  # DX...: waveBasin3D, the waves' uniformity across the width at x = 6 m (<= 3 %)
  for dx in "$@"; do
    run waveBasin3D "dx$dx-13s" waveBasin3D "setKey system/setupDict dx $dx" "setKey system/controlDict endTime 13" ||
      continue
    check $PY "$checks/waveUniformity.py" . --window 9 13 --json ../metrics.json
  done
}

sphericLadder() {  # END DX...
  local end=$1
  shift
  for dx in "$@"; do
    run damBreak3D "dx$dx-${end}s" damBreak3D "setKey system/setupDict dx $dx" "setKey system/controlDict endTime $end" \
      "setKey system/controlDict writeInterval 0.1" || continue
    check $PY "$checks/spheric.py" . --end "$end" --json ../metrics.json --plot ../waterLevel.png \
      --pressure-plot ../pressure.png
  done
}

# stability RUN-NAME TUTORIAL END DX: a hard case run to its end; the check is that it finished
# without blow-up, lost no fluid particle and let none through a wall (runSummary --stable).
stability() {
  run "$1" "dx$4-${3}s" "$2" "setKey system/setupDict dx $4" "setKey system/controlDict endTime $3" || return 0
  check $PY "$checks/runSummary.py" . --every 4 --stable --json ../metrics.json
}

# standardRuns: the issues' targets at the tutorials' resolutions, with one coarser and one finer
# where a 2D run is cheap, the wave models' table and the stability suite: about 7 h on 2 threads
# (docs/validation.md, "The validation suite", the cost of each run).
standardRuns() {
  hydrostaticLadder 5 0.02 0.01 0.005
  hydrostaticLadder 100 0.01
  damBreakLadder 0.02 0.01 0.005
  lobovskyLadder 0.0075 0.005 0.003
  wavesLadder 20 0.03 0.02 0.012
  wavesModels 0.02 20
  wavesLadder 60 0.012 0.02
  sphericLadder 2 0.0367 0.0275 0.0183
  sphericLadder 6 0.0275
  basin3D 0.1 0.05
  cylinderCases 0.05 0.4 A B
  breakwaterCases 0.027778 0.4 dfp
  stability sloshingTank2D sloshingTank2D 10 0.01
  stability plungingBreaker2D plungingBreaker2D 20 0.015
}

# studyRuns (--studies): what the docs' studies measured beside the targets: the scheme's options
# on the waves, the interFoam peer, the cylinder's wall models, feet, half basins, corrections and
# dx 0.035, the breakwater at its tutorial's dx 0.02, finer stability runs (about 20 h on 2 threads).
studyRuns() {
  wavesDissipation 0.02 20
  wavesNoAbsorption 0.02 60
  wavesPeer 0.01 0.4 60
  cylinderFoot=onBed cylinderVisc=artificial cylinderCases 0.05 0.2 A B
  cylinderFoot=onBed cylinderVisc=artificial cylinderCases 0.05 0.4 A B
  cylinderFoot=onBed cylinderCases 0.05 0.4 A B
  cylinderWalls=dfp cylinderCases 0.05 0.4 A
  cylinderFoot=onBed cylinderWalls=dfp cylinderCases 0.05 0.4 A
  cylinderHalf 0.05 0.4 dfp A
  cylinderCases 0.035 0.4 A
  cylinderCorrection=0.85 cylinderCases 0.05 0.4 A
  cylinderCorrection=symmetricCSPM cylinderCases 0.05 0.4 A
  cylinderCorrection=region cylinderCases 0.05 0.4 A
  cylinderEmpty=yes cylinderCases 0.05 0.4 A
  cylinderPrecision=double cylinderCases 0.05 0.4 A
  cylinderPrecision=double cylinderEmpty=yes cylinderCases 0.05 0.4 A
  cylinderPrecision=double cylinderSides=periodic cylinderCases 0.05 0.4 A
  cylinderHCoef=1.5 cylinderLayers=2 cylinderDelta=0.1 cylinderMaxDt=0.001 cylinderCases 0.05 0.4 A B  # until session 33
  cylinderDelta=0.1 cylinderCases 0.05 0.4 A
  cylinderMaxDt=0.001 cylinderCases 0.05 0.4 A  # the step's share of the result
  cylinderFluidLayers=3 cylinderCases 0.05 0.4 A
  cylinderRelax=lattice cylinderCases 0.05 0.4 A
  cylinderHalf 0.05 0.4 paper A
  cylinderVisc=laminar cylinderFoot=throughBed cylinderHalf 0.05 0.4 ghost A
  breakwaterCases 0.02
  stability sloshingTank2D sloshingTank2D 10 0.005
  stability plungingBreaker2D plungingBreaker2D 20 0.01
}

levelRuns() {  # LEVEL: the level's runs
  local level=$1
  case $level in
    quick)  # bounds for these coarse resolutions (the issues' targets are for the finer ones)
      hydrostaticTol="--tol-bottom 0.03 --tol-rms 0.03 --tol-speed 0.02"
      frontTol=0.25
      lobovskyTol="--tol-peak 0.1 --tol-mean 0.3"
      wavesTol="--xmax 6 --height-tol 0.35 --rms-tol 0.25 --drift-tol 0.08 --kr-tol 0.15 --probe-tol 0.5 --sponge-tol 1"
      hydrostaticLadder 2 0.02 0.01
      damBreakLadder 0.04 0.02
      lobovskyLadder 0.015 0.01
      wavesLadder 12 0.04 0.03
      sphericLadder 0.6 0.08
      stability sloshingTank2D sloshingTank2D 4 0.02
      stability plungingBreaker2D plungingBreaker2D 10 0.03
      ;;
    standard | studies | full)  # the issues' own targets are checked (and reported) as they are
      hydrostaticTol="" frontTol=0.05 lobovskyTol="" wavesTol=""
      [ "$level" = studies ] || standardRuns
      # --standard --only CASE[/LABEL] finds the studies' runs too, so each documented command runs
      [ "$level" = standard ] && [ -z "${SPH_VALIDATION_ONLY:-}" ] || studyRuns
      if [ "$level" = full ]; then
        damBreakLadder 0.0025
        lobovskyLadder 0.002
        wavesLadder 20 0.006
        sphericLadder 2 0.0092
        cylinderCases 0.02 0.4 A B  # the paper's dx (§6.1), cflNumber 0.4 as --standard
      fi
      ;;
  esac
}

suite() {
  local level=$1 r
  if [ -n "${SPH_VALIDATION_LIST:-}" ]; then  # bin/validate --list: the level's runs, one a line
    suiteDry=1 levelRuns "$level"
    for r in $suiteRuns; do echo "$r"; done
    return 0
  fi
  if [[ "${SPH_VALIDATION_ONLY:-}" == */* ]]; then  # a dry pass names the level's runs first
    suiteDry=1 levelRuns "$level"
    onlyUnknown || return 1
  fi
  mkdir -p "$out"
  export checks
  levelRuns "$level"
  cd "$root" || exit 1
  $PY "$root/tests/validation/report.py" "$out" --level "${level/studies/standard}"
  return $suiteFailed
}
