# cmake -DINPUT=page.html -DOUTPUT=page.cpp -P embed_page.cmake: the page's
# bytes as a C++ array behind cosim::live::LivePage() (live_page.h).
file(READ "${INPUT}" _hex HEX)
string(LENGTH "${_hex}" _hex_length)
math(EXPR _size "${_hex_length} / 2")
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," _bytes "${_hex}")
string(REGEX REPLACE "(0x[0-9a-f][0-9a-f],0x[0-9a-f][0-9a-f],0x[0-9a-f][0-9a-f],0x[0-9a-f][0-9a-f],0x[0-9a-f][0-9a-f],0x[0-9a-f][0-9a-f],0x[0-9a-f][0-9a-f],0x[0-9a-f][0-9a-f],0x[0-9a-f][0-9a-f],0x[0-9a-f][0-9a-f],0x[0-9a-f][0-9a-f],0x[0-9a-f][0-9a-f],0x[0-9a-f][0-9a-f],0x[0-9a-f][0-9a-f],0x[0-9a-f][0-9a-f],0x[0-9a-f][0-9a-f])" "\\1\n" _bytes "${_bytes}")
file(WRITE "${OUTPUT}.tmp" "// Generated from ${INPUT} by embed_page.cmake: do not edit.\n#include \"cosim/live/live_page.h\"\n\nnamespace cosim::live {\nnamespace {\nconst unsigned char kPage[${_size}] = {\n${_bytes}};\n}  // namespace\n\nstd::string_view LivePage() noexcept { return {reinterpret_cast<const char*>(kPage), sizeof kPage}; }\n\n}  // namespace cosim::live\n")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.tmp")
