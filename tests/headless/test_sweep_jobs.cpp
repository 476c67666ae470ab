// A sweep beyond one process: `sweep --emit-jobs` writes one `sweep-run DIR K` command per run,
// GNU parallel or a Slurm array (a fake sbatch here) runs them, `sweep --collect DIR` gathers
// runs/K.csv into the same runs.csv and summary.csv as the sweep in-process; a missing or
// damaged run file is named. Also: the runs at n = all training rows copied from repeat 1.
#include <gtest/gtest.h>

#include <cocotte/run/sweep.hpp>
#include <filesystem>
#include <sstream>
#include <string>

#include "cli_runner.hpp"

namespace cocotte::testing {
namespace {

namespace fs = std::filesystem;

const std::string kStepData = test_support::step_data_file();
const std::string kStepStructure = test_support::step_structure_file();

std::string sweep_options(const std::string& points = "10,20", const std::string& repeats = "2") {
    return "sweep --data " + quote(kStepData) + " --structure " + quote(kStepStructure) +
           " --test " + quote(kStepData) + " --test-structure " + quote(kStepStructure) +
           " --points " + points + " --repeats " + repeats +
           " --seed 7 --variant 'euclidean=--metric euclidean'"
           " --baseline nearest-neighbour --baseline global-polynomial"
           " --baseline forest-regression";
}

// Every line without its last `columns` fields (the wall-time ones).
std::string without_last(const std::string& text, int columns) {
    std::string out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        for (int c = 0; c < columns; ++c) line = line.substr(0, line.rfind(','));
        out += line + "\n";
    }
    return out;
}

std::size_t line_count(const std::string& text) {
    return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

// The in-process sweep's runs.csv and summary.csv, wall time left out.
struct Results {
    std::string runs;
    std::string summary;
};

Results in_process(const ScratchDir& scratch, const std::string& folder,
                   const std::string& options = sweep_options()) {
    const CliResult result = run_cli(options + " --jobs 2 -o " + quote(scratch / folder), scratch);
    EXPECT_EQ(result.exit_code, 0) << result.err;
    return {without_last(read_text(scratch / (folder + "/runs.csv")), 1),
            without_last(read_text(scratch / (folder + "/summary.csv")), 2)};
}

Results collected(const ScratchDir& scratch, const std::string& folder) {
    const CliResult collect = run_cli("sweep --collect " + quote(scratch / folder), scratch);
    EXPECT_EQ(collect.exit_code, 0) << collect.err;
    EXPECT_TRUE(std::filesystem::exists(scratch / (folder + "/curves.png")));
    return {without_last(read_text(scratch / (folder + "/runs.csv")), 1),
            without_last(read_text(scratch / (folder + "/summary.csv")), 2)};
}

// Emits the jobs of `options` into scratch/folder and returns the jobs file.
std::string emit(const ScratchDir& scratch, const std::string& folder,
                 const std::string& options = sweep_options()) {
    const std::string jobs = scratch / (folder + "-jobs.txt");
    const CliResult result = run_cli(
        options + " --emit-jobs " + quote(jobs) + " -o " + quote(scratch / folder), scratch);
    EXPECT_EQ(result.exit_code, 0) << result.err;
    return jobs;
}

TEST(SweepJobs, EmitThroughGnuParallelAndCollectGiveTheInProcessResults) {
    if (!test_support::have_command("parallel")) {
        GTEST_SKIP() << "GNU parallel is not installed (apt-get install parallel; .ci/deps.sh "
                        "does)";
    }
    ScratchDir scratch;
    const Results expected = in_process(scratch, "inline");
    const std::string jobs = emit(scratch, "jobs");
    const std::string lines = read_text(jobs);
    ASSERT_EQ(line_count(lines), 5u * 2 * 2) << lines;  // 5 variants x 2 sizes x 2 repeats
    EXPECT_NE(lines.find(" sweep-run "), std::string::npos) << lines;
    EXPECT_FALSE(fs::exists(scratch / "jobs/runs.csv"));  // nothing ran

    const CliResult parallel = test_support::run_command("parallel -j 2 < " + quote(jobs), scratch);
    ASSERT_EQ(parallel.exit_code, 0) << parallel.err;
    const Results got = collected(scratch, "jobs");
    EXPECT_EQ(got.summary, expected.summary);
    EXPECT_EQ(got.runs, expected.runs);
    EXPECT_EQ(line_count(got.summary), 1u + 5 * 2);
}

TEST(SweepJobs, CollectNamesAMissingRunAndTheLineAndFieldOfADamagedOne) {
    ScratchDir scratch;
    const std::string jobs = emit(scratch, "dir");
    // The jobs file is a shell script too: one command a line.
    ASSERT_EQ(test_support::run_command("bash " + quote(jobs), scratch).exit_code, 0);
    ASSERT_EQ(run_cli("sweep --collect " + quote(scratch / "dir"), scratch).exit_code, 0);

    // Run 7: variant euclidean (runs 5 to 8), n 20, repeat 1.
    const fs::path seventh = scratch / "dir/runs/7.csv";
    const std::string kept = read_text(seventh);
    fs::remove(seventh);
    const CliResult missing = run_cli("sweep --collect " + quote(scratch / "dir"), scratch);
    EXPECT_EQ(missing.exit_code, 1);
    EXPECT_NE(missing.err.find("1 of 20 runs are missing"), std::string::npos) << missing.err;
    EXPECT_NE(missing.err.find("run 7 (variant euclidean, n 20, repeat 1)"), std::string::npos)
        << missing.err;
    EXPECT_NE(missing.err.find(seventh.string() + " is missing"), std::string::npos) << missing.err;

    // Its job again: only it is learned, and the collect succeeds.
    const CliResult again = run_cli("sweep-run " + quote(scratch / "dir") + " 7", scratch);
    ASSERT_EQ(again.exit_code, 0) << again.err;
    EXPECT_EQ(without_last(read_text(seventh), 1), without_last(kept, 1));
    EXPECT_EQ(run_cli("sweep --collect " + quote(scratch / "dir"), scratch).exit_code, 0);

    // A bad models field on run 3's row: the file, line 2, the field.
    const std::string third = scratch / "dir/runs/3.csv";
    std::string text = read_text(third);
    const std::size_t row = text.find('\n') + 1;
    std::size_t field = row;
    for (int comma = 0; comma < 4; ++comma) field = text.find(',', field) + 1;
    text.replace(field, text.find(',', field) - field, "x");
    write_text(third, text);
    const CliResult damaged = run_cli("sweep --collect " + quote(scratch / "dir"), scratch);
    EXPECT_EQ(damaged.exit_code, 1);
    EXPECT_NE(damaged.err.find(third + ":2: models: "), std::string::npos) << damaged.err;

    // Another run's file in run 3's place.
    write_text(third, read_text(scratch / "dir/runs/4.csv"));
    const CliResult swapped = run_cli("sweep --collect " + quote(scratch / "dir"), scratch);
    EXPECT_EQ(swapped.exit_code, 1);
    EXPECT_NE(swapped.err.find(third + ":2: repeat: is 2, but the file is run 3 (variant "
                                       "default, n 20, repeat 1)'s"),
              std::string::npos)
        << swapped.err;

    const CliResult beyond = run_cli("sweep-run " + quote(scratch / "dir") + " 21", scratch);
    EXPECT_NE(beyond.exit_code, 0);
    EXPECT_NE(beyond.err.find("K must be"), std::string::npos) << beyond.err;
    const CliResult nowhere = run_cli("sweep --collect " + quote(scratch / "none"), scratch);
    EXPECT_EQ(nowhere.exit_code, 1);
    EXPECT_NE(nowhere.err.find("sweep.txt: file: is missing"), std::string::npos) << nowhere.err;
    const auto manifest = scratch.write("bad/sweep.txt", "cocotte-sweep 1\n--points 10\n--dat x\n");
    const CliResult bad = run_cli("sweep --collect " + quote(scratch / "bad"), scratch);
    EXPECT_EQ(bad.exit_code, 1);
    EXPECT_NE(bad.err.find(manifest.string() + ":3: --dat: is not a sweep option"),
              std::string::npos)
        << bad.err;
}

TEST(SweepJobs, CollectTakesNoOtherOptionAndASweepNeedsItsOwn) {
    ScratchDir scratch;
    const CliResult both = run_cli("sweep --collect dir --points 10", scratch);
    EXPECT_EQ(both.exit_code, 2);
    EXPECT_NE(both.err.find("--points cannot be given with it"), std::string::npos) << both.err;
    const CliResult none = run_cli("sweep --points 10 -o dir", scratch);
    EXPECT_EQ(none.exit_code, 2);
    EXPECT_NE(none.err.find("--data is required"), std::string::npos) << none.err;
    const CliResult jobs = run_cli(sweep_options() + " --emit-jobs j.txt --jobs 2 -o dir", scratch);
    EXPECT_EQ(jobs.exit_code, 2);
    EXPECT_NE(jobs.err.find("--jobs with --emit-jobs"), std::string::npos) << jobs.err;
}

// The runs at n = all 40 rows are copies of repeat 1 in-process; learned one by one as jobs
// they give the same rows.
TEST(SweepJobs, RunsAtAllTrainingRowsAreCopiesOfRepeatOneAndEqualLearnedOnes) {
    ScratchDir scratch;
    const std::string options = sweep_options("20,40", "3");
    const CliResult result =
        run_cli(options + " --jobs 2 -o " + quote(scratch / "inline"), scratch);
    ASSERT_EQ(result.exit_code, 0) << result.err;
    EXPECT_NE(result.err.find("10 of them at n = all 40 training rows are copies of repeat 1"),
              std::string::npos)
        << result.err;
    const std::string runs = read_text(scratch / "inline/runs.csv");
    const std::string jobs = emit(scratch, "jobs", options);
    ASSERT_EQ(test_support::run_command("bash " + quote(jobs), scratch).exit_code, 0);
    const Results got = collected(scratch, "jobs");
    EXPECT_EQ(got.runs, without_last(runs, 1));
    EXPECT_EQ(got.summary, without_last(read_text(scratch / "inline/summary.csv"), 2));
    EXPECT_NE(runs.find("default,40,3," + std::to_string(run::subset_seed(7, 40, 3)) + ","),
              std::string::npos)
        << runs;

    // Resumed after repeat 1 at n = 40 alone was kept: its copies come back without learning.
    std::string cut = runs.substr(0, runs.find("default,40,2,"));
    write_text(scratch / "inline/runs.csv", cut);
    const CliResult rest = run_cli(options + " -o " + quote(scratch / "inline"), scratch);
    ASSERT_EQ(rest.exit_code, 0) << rest.err;
    EXPECT_EQ(without_last(read_text(scratch / "inline/runs.csv"), 1), without_last(runs, 1));
}

// tools/slurm-sweep.sh against a fake sbatch that records its arguments and runs the jobs here:
// an array of one task per line, then the collect job, after the array.
TEST(SweepJobs, SlurmScriptSubmitsAnArrayAndADependentCollect) {
    ScratchDir scratch;
    const Results expected = in_process(scratch, "inline");
    const std::string jobs = emit(scratch, "slurm");
    const auto shim = scratch.write("bin/sbatch", R"(#!/usr/bin/env bash
# A fake sbatch: logs its arguments, runs the job at once, prints a job id as --parsable does.
set -euo pipefail
log="$(dirname "$0")/sbatch.log"
echo "$*" >> "$log"
id=$((100 + $(wc -l < "$log")))
array="" wrap="" dependency="" script=""
for argument in "$@"; do
  case "$argument" in
    --array=*) array=${argument#--array=} ;;
    --wrap=*) wrap=${argument#--wrap=} ;;
    --dependency=*) dependency=${argument#--dependency=} ;;
    -*) ;;
    *) script=$argument ;;
  esac
done
if [ -n "$dependency" ]; then
  # The job it waits for must have been submitted, and (here) finished.
  grep -qx "${dependency#afterok:}" "$(dirname "$0")/done.txt"
fi
if [ -n "$array" ]; then
  for ((task = ${array%-*}; task <= ${array#*-}; task++)); do
    SLURM_ARRAY_TASK_ID=$task bash "$script" > /dev/null
  done
elif [ -n "$wrap" ]; then
  bash -c "$wrap" > /dev/null
else
  bash "$script" > /dev/null
fi
echo "$id" >> "$(dirname "$0")/done.txt"
echo "$id"
)");
    fs::permissions(shim, fs::perms::owner_all);
    const CliResult submitted = test_support::run_command(
        "PATH=" + quote(shim.parent_path().string()) + ":\"$PATH\" bash " +
            quote(std::string(COCOTTE_TOOLS_DIR) + "/slurm-sweep.sh") + " " + quote(jobs) + " " +
            quote(scratch / "slurm") + " --partition=short",
        scratch);
    ASSERT_EQ(submitted.exit_code, 0) << submitted.err;
    EXPECT_NE(submitted.out.find("submitted array job 101 (20 runs) and collect job 102"),
              std::string::npos)
        << submitted.out;
    const std::string log = read_text(shim.parent_path() / "sbatch.log");
    std::istringstream lines(log);
    std::string array_line, collect_line;
    std::getline(lines, array_line);
    std::getline(lines, collect_line);
    EXPECT_NE(array_line.find("--array=1-20"), std::string::npos) << log;
    EXPECT_NE(array_line.find("--partition=short"), std::string::npos) << log;
    EXPECT_NE(collect_line.find("--dependency=afterok:101"), std::string::npos) << log;
    EXPECT_NE(collect_line.find("sweep --collect"), std::string::npos) << log;
    EXPECT_EQ(without_last(read_text(scratch / "slurm/summary.csv"), 2), expected.summary);
    EXPECT_EQ(without_last(read_text(scratch / "slurm/runs.csv"), 1), expected.runs);
}

}  // namespace
}  // namespace cocotte::testing
