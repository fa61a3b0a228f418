# eclat-rockgen: writes the tileable rock texture set in assets/textures/rock.
add_executable(eclat-rockgen rockgen.cpp)
target_link_libraries(eclat-rockgen PRIVATE PkgConfig::OIIO glm::glm)
eclat_warnings(eclat-rockgen)
