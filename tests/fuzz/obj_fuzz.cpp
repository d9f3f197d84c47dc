// obj_fuzz.cpp — libFuzzer target: an OBJ and the MTL library every `mtllib` of it gets, split
// by FuzzedDataProvider (the OBJ is ConsumeRandomLengthString: it ends at a backslash followed by
// another character, "\\" stands for one backslash; the MTL is the rest). Framed as
// `eclair render mesh.obj` frames it, then the oracle of fuzz_oracle.h.
#include <fuzzer/FuzzedDataProvider.h>

#include "fuzz_oracle.h"
#include "io/obj_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    FuzzedDataProvider input(data, size);
    const std::string obj = input.ConsumeRandomLengthString();
    const std::string mtl = input.ConsumeRemainingBytesAsString();
    return eclair::fuzz::runTarget(data, size, [&](std::string_view) {
        eclair::Scene scene = eclair::parseObj(obj, "fuzz.obj", [&](const std::string&) {
            return eclair::MtlLibrary{"fuzz.mtl", mtl};
        });
        eclair::frameMeshScene(scene);
        return scene;
    });
}
