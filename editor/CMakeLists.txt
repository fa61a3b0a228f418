# eclat-editor: core/ is the document model (no GL), app/ the executable.
add_subdirectory(core)
add_subdirectory(app)
