# Files in and out: the JSON, NFF and OBJ/MTL scene readers with includes, and image files
# (written by image_io, read back by image_reader; PNG through libpng, EXR through OpenEXR).
add_library(eclair_io STATIC
    decimal_number.cpp
    exr_file.cpp
    hdr_file.cpp
    image_io.cpp
    image_reader.cpp
    json_reader.cpp
    metadata_sidecar.cpp
    piece_file.cpp
    mtl_reader.cpp
    nff_reader.cpp
    obj_reader.cpp
    png_file.cpp
    scene_loader.cpp
    text_file.cpp)
target_link_libraries(eclair_io
    PUBLIC eclair_scene nlohmann_json::nlohmann_json
    PRIVATE PkgConfig::STB PNG::PNG OpenEXR::OpenEXR eclair_warnings)
