# The dashboard process (subscriber only, never writes a topic): a DDS-free state model
# (state/), the terminal view (terminal/), the web view (web/), the DDS subscription (dds/)
# and the process main.
add_subdirectory(state)
