// Benchmark .cfg reader (bench/benchmark_config.h, parseBenchmarkConfig). The text is read as if it were a file
// of configs/benchmarks/quick/, so that the seeds' relative paths resolve to real robots and scenes.
// InputError is the expected answer to a bad file; anything else escaping, or any sanitizer report, is a bug.
#include "benchmark_config.h"
#include "burstar/error.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerInitialize(int *, char ***)
{
    burstar::fuzz::quietLibraries();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    static const std::string path = std::string(BURSTAR_SOURCE_DIR) + "/configs/benchmarks/quick/fuzz.cfg";
    try
    {
        burstar::bench::parseBenchmarkConfig(burstar::fuzz::text(data, size), path);
    }
    catch (const burstar::InputError &)
    {
    }
    return 0;
}
