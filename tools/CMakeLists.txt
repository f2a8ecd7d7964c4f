# tools come with the CLI issue
