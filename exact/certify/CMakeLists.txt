# psp::certify: the certificate of every decision of a build
# (docs/certificate-format.md), checked by psp::checker.
add_library(psp_certify certify.cpp)
add_library(psp::certify ALIAS psp_certify)
target_link_libraries(psp_certify PUBLIC psp_tree)
