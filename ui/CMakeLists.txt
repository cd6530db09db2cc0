add_library(waymark_ui INTERFACE)
