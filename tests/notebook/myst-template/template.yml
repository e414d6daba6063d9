# A minimal MyST site template, local, for the MyST test: `myst build --html` asks
# api.mystmd.org for its usual themes, which cannot be reached here, and no registry carries a
# built theme (the @myst-theme/* 1.4.1 npm packages are the libraries themes are made of).
# myst runs `build.start` with PORT and CONTENT_CDN_PORT, waits for a line with an http://
# address, fetches each page and copies public/ into the site.
myst: v1
kind: site
title: quatlab MyST test template
build:
  install: echo nothing to install
  start: node server.mjs
