# SPDX-License-Identifier: Apache-2.0
add_subdirectory(author_scene)
add_subdirectory(validate_material)
add_subdirectory(plugins/brilliance)
