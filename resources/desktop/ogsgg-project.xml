<?xml version="1.0" encoding="UTF-8"?>
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-ogsgg-project">
    <comment>OG-SGG Studio project</comment>
    <sub-class-of type="application/json"/>
    <glob pattern="*.ogsgg-project"/>
    <icon name="ogsgg-studio"/>
  </mime-type>
</mime-info>
