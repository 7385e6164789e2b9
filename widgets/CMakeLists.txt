# Qt views and panels (issue 4).
