# widgets/jobs: the background-job runner every long GUI computation goes through (one worker thread per
# runner, coalesced requests, results and progress delivered on the GUI thread).
target_sources(stewart_widgets PRIVATE
  job_runner.cpp
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/jobs/job_runner.h)
