#pragma once
// The module's parts (engine/assets/oiio/, built into libeclat_oiio.so only): each is one entry
// of the table in assets/oiio_module.hpp, and none lets an exception out.
#include "assets/oiio_module.hpp"

namespace eclat::oiio_module {

Reader* open_image(const char* name, const std::uint8_t* data, std::size_t size, ImageHeader* header, std::string* error);
bool read_rgba(Reader* reader, void* rgba, std::string* error);
void close_image(Reader* reader);
bool save_image(const char* path, const char* format, int width, int height, bool f32, const void* rgba, std::string* error);
bool compare_images(const char* actual_path, const std::uint8_t* actual_rgba8, int width, int height, const char* expected_path,
                    const CompareRequest* request, CompareReport* report, std::string* error);
bool draw_text(std::uint8_t* rgba8, int width, int height, int x, int y, const char* text, int font_px, const char* font,
               const float* colour, int colour_channels, bool centre_y, std::string* error);
bool bake_filmic(const char* config_path, const char* look, FilmicTables* tables, std::string* error);
bool apply_filmic(const char* config_path, const char* look, float* rgb, std::size_t count, std::string* error);

}  // namespace eclat::oiio_module
