# psp::tools: what the command line runs on top of the library: the build
# pipeline, the paper's experiment, audits of foreign trees and theorem
# checks. The one layer of exact/ that may use the independent checker.
add_library(psp_tools pipeline.cpp experiment.cpp audit.cpp theorems.cpp skeleton_lemma.cpp)
add_library(psp::tools ALIAS psp_tools)
target_link_libraries(psp_tools PUBLIC psp_certify psp_checker)
