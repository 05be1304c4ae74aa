# The HTML report (Doxygen). Configured always; built by `make report`, which first runs
# every chapter program so that the figures exist. Doxygen does not search IMAGE_PATH
# recursively, so each chapter's output folder is listed; the benchmark's plot is the one
# recorded in docs/results/ (`make report-results` renews it).
file(GLOB chapter_dirs RELATIVE ${PROJECT_SOURCE_DIR}/chapters ${PROJECT_SOURCE_DIR}/chapters/[0-9][0-9]_*)
set(MOTOR_DOC_IMAGE_PATH "${PROJECT_SOURCE_DIR}/docs/results")
foreach(dir ${chapter_dirs})
  string(SUBSTRING ${dir} 0 2 number)
  string(APPEND MOTOR_DOC_IMAGE_PATH " ${PROJECT_SOURCE_DIR}/out/chapter-${number}")
endforeach()
configure_file(Doxyfile.in ${PROJECT_BINARY_DIR}/report/Doxyfile @ONLY)
