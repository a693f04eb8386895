# The Qt workbench: see src/app/README in the workbench issue.
