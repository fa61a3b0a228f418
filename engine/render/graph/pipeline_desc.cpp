#include "render/graph/pipeline_desc.hpp"

namespace eclat {

const ResourceDesc* PipelineDesc::find_resource(std::string_view name) const {
    for (const auto& resource : resources)
        if (resource.name == name) return &resource;
    return nullptr;
}

const ProgramDesc* PipelineDesc::find_program(std::string_view name) const {
    for (const auto& program : programs)
        if (program.name == name) return &program;
    return nullptr;
}

}  // namespace eclat
