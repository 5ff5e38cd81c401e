#!/usr/bin/env bash
# Runs every fuzzer of BUILD_DIR/bin for SECONDS each from its seed corpus (the project's own
# valid files), keeping what each finds in BUILD_DIR/fuzz/<name>. A crash, a hang (10 s), a
# leak or a sanitizer report fails the run, and libFuzzer keeps the input as crash-*.
# usage: tests/fuzz/run.sh BUILD_DIR SECONDS [FUZZER...]
set -euo pipefail
if [[ "${1:-}" == "--help" || $# -lt 2 ]]; then
  echo "usage: tests/fuzz/run.sh BUILD_DIR SECONDS [FUZZER...]"
  [[ "${1:-}" == "--help" ]] && exit 0 || exit 2
fi
build=$(cd "$1" && pwd)
seconds=$2
shift 2
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
fuzzers=("$@")
if [[ ${#fuzzers[@]} -eq 0 ]]; then
  fuzzers=(fuzz_candump fuzz_qp_file fuzz_urdf fuzz_yaml_readers fuzz_can_frames fuzz_cycle_messages
           fuzz_human_state fuzz_cycles_csv fuzz_mvnx fuzz_recording)
fi

seeds="$build/fuzz/seeds"
rm -rf "$seeds"
mkdir -p "$seeds"/{fuzz_candump,fuzz_qp_file,fuzz_urdf,fuzz_yaml_readers,fuzz_can_frames,fuzz_cycle_messages,fuzz_human_state,fuzz_cycles_csv,fuzz_mvnx,fuzz_recording}
trace="$source_dir/tests/hil/traces/lift_start"
head -n 400 "$trace/can.log" > "$seeds/fuzz_candump/lift_start.log"
cp "$source_dir"/tests/unit/qp/data/*.qp "$seeds/fuzz_qp_file/"
for u in "$source_dir"/models/*/*.urdf; do cp "$u" "$seeds/fuzz_urdf/"; done
# The YAML fuzzer's first byte picks the reader: 0 scenario, 1 parameters, 2 references, 3 drives.
{ printf '\x00'; cat "$source_dir/models/scenarios/paper.yaml"; } > "$seeds/fuzz_yaml_readers/scenario"
{ printf '\x01'; printf 'period: 0.001\npostural_kp: [1, 2]\n'; } > "$seeds/fuzz_yaml_readers/parameters"
{ printf '\x02'; cat "$trace/references.yaml"; } > "$seeds/fuzz_yaml_readers/references"
{ printf '\x03'; cat "$source_dir/models/scenarios/paper.yaml"; } > "$seeds/fuzz_yaml_readers/drives"
head -c 4000 /dev/zero > "$seeds/fuzz_can_frames/zeros"
# One sensors message with two values (magic, version 1, kind 1, phase 1).
printf 'ELLS\x01\x01\x01\x00\x07\x00\x00\x00\x00\x00\x00\x00\x40\x42\x0f\x00\x00\x00\x00\x00\x00\x00\x00\x00\x02\x00\x00\x00\x00\x00\x00\x00\x00\x00\xf0\x3f\x00\x00\x00\x00\x00\x00\x00\x40' \
  > "$seeds/fuzz_cycle_messages/sensors"
head -c 2048 /dev/zero > "$seeds/fuzz_human_state/zeros"
printf 'phase,cycle,now_ns,a[0],a[1],b\nhold,0,1000000,1,2,3\nrun,1,2000000,1.5,-2e-3,3\n' > "$seeds/fuzz_cycles_csv/rows.csv"
# Two frames of two segments and one sensor, as write_mvnx writes them, one calibration frame.
cat > "$seeds/fuzz_mvnx/two_frames.mvnx" <<'MVNX'
<?xml version="1.0" encoding="UTF-8"?>
<mvnx version="4">
  <subject label="synthetic" frameRate="60" segmentCount="2">
    <segments>
      <segment label="Pelvis" id="1"/>
      <segment label="T8" id="2"/>
    </segments>
    <sensors>
      <sensor label="Pelvis"/>
    </sensors>
    <frames segmentCount="2" sensorCount="1">
    <frame time="0" index="-1" type="identity">
      <orientation>1 0 0 0 1 0 0 0</orientation>
    </frame>
    <frame time="0.000000" index="0" type="normal">
      <orientation>1 0 0 0 0.99875 0 0 0.0499792</orientation>
      <position>0 0 1 0 0 1.3</position>
      <angularVelocity>0 0 6 0 0 0</angularVelocity>
      <sensorFreeAcceleration>0.1 0 0</sensorFreeAcceleration>
      <sensorOrientation>1 0 0 0</sensorOrientation>
    </frame>
    <frame time="16.666667" index="1" type="normal">
      <orientation>0.99875 0 0 0.0499792 1 0 0 0</orientation>
      <position>0 0 1.01 0 0 1.3</position>
      <angularVelocity>0 0 6 0 0 0</angularVelocity>
      <sensorFreeAcceleration>0 0 -0.2</sensorFreeAcceleration>
      <sensorOrientation>1 0 0 0</sensorOrientation>
    </frame>
    </frames>
  </subject>
</mvnx>
MVNX
# Two frames of one IMU and both shoes (host/perception/README.md, "Recording format").
cat > "$seeds/fuzz_recording/two_frames.rec" <<'REC'
ergolift-recording 1
sensor pelvis_imu
shoe l_shoe l_shoe_front_ft l_shoe_rear_ft
shoe r_shoe r_shoe_front_ft r_shoe_rear_ft
data
0.00 2 1 0 0 0 0.1 0 0 0 0 9.81 0 0 1  1 0 0 367 0 0 0 0 0 367 0 0 0  1 0 0 367 0 0 0 0 0 367 0 0 0
0.01 1 1 0 0 0 0.1 0 0 0 0 9.81 nan nan nan  1 0 0 360 0 0 0 0 0 370 0 0 0  0 nan nan nan nan nan nan nan nan nan nan nan nan
end
REC

# Leaks inside third-party libraries, each named with its reason in lsan.supp.
export LSAN_OPTIONS="suppressions=$source_dir/tests/fuzz/lsan.supp:print_suppressions=0"
status=0
for f in "${fuzzers[@]}"; do
  corpus="$build/fuzz/$f"
  mkdir -p "$corpus"
  log="$build/fuzz/$f.log"
  if (cd "$build/fuzz" && "$build/bin/$f" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
        -print_final_stats=1 "$corpus" "$seeds/$f" > "$log" 2>&1); then
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
    cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*' || echo '?')
    echo "$f: ok, $runs executions, coverage $cov edges in ${seconds} s"
  else
    echo "$f: FAILED (see $log)"
    tail -n 30 "$log"
    status=1
  fi
done
exit $status
