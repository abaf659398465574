# Warnings are errors on every target of the project.
add_compile_options(-Wall -Wextra -Werror -Wshadow -Wcast-align
                    $<$<COMPILE_LANGUAGE:CXX>:-Wold-style-cast> $<$<COMPILE_LANGUAGE:CXX>:-Woverloaded-virtual> $<$<COMPILE_LANGUAGE:CXX>:-Wnon-virtual-dtor> -Wnull-dereference)
