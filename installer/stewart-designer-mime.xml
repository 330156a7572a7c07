<?xml version="1.0" encoding="UTF-8"?>
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-stewart-design+json">
    <comment>Stewart platform design</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="stewart-designer"/>
    <glob pattern="*.stewart.json" weight="60"/>
  </mime-type>
</mime-info>
