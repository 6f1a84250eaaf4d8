<?xml version="1.0" encoding="UTF-8" standalone="no"?>
<catalog prefer="public" xmlns="urn:oasis:names:tc:entity:xmlns:xml:catalog">
    <group id="Folder Repository, directory=, recursive=true, Auto-Update=false, version=2" prefer="public" xml:base="">
        <uri id="User Entered Import Resolution" name="http://example.org/modular/middle" uri="parts/middle.owl"/>
    </group>
</catalog>
