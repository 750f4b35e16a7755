#!/usr/bin/env python3
"""Give every file and folder of the UPM package a Unity .meta with a fresh random GUID.

usage: tools/metas.py [PACKAGE_DIR]   (default Packages/com.polimi.shaderevo)

Existing metas are never touched (their GUIDs are referenced by asmdefs, materials and
graphs); only missing ones are written, with the canonical body Unity writes for the asset
type. Folders ending in '~' and hidden entries are skipped, as Unity's asset database does.
"""
import os, sys, uuid

TRAILER = "  externalObjects: {}\n  userData: \n  assetBundleName: \n  assetBundleVariant: \n"

def body(path):
    name = os.path.basename(path)
    ext = os.path.splitext(name)[1].lower()
    if os.path.isdir(path):
        return "folderAsset: yes\nDefaultImporter:\n" + TRAILER
    if ext == ".cs":
        return ("MonoImporter:\n  externalObjects: {}\n  serializedVersion: 2\n  defaultReferences: []\n"
                "  executionOrder: 0\n  icon: {instanceID: 0}\n  userData: \n  assetBundleName: \n  assetBundleVariant: \n")
    if ext == ".asmdef":
        return "AssemblyDefinitionImporter:\n" + TRAILER
    if name == "package.json":
        return "PackageManifestImporter:\n" + TRAILER
    if ext == ".uss":
        return ("ScriptedImporter:\n  internalIDToNameTable: []\n  externalObjects: {}\n  serializedVersion: 2\n"
                "  userData: \n  assetBundleName: \n  assetBundleVariant: \n"
                "  script: {fileID: 12385, guid: 0000000000000000e000000000000000, type: 0}\n  disableValidation: 0\n")
    if ext in (".json", ".md", ".txt", ".tsv", ".bytes"):
        return "TextScriptImporter:\n" + TRAILER
    if ext in (".shadergraph", ".shadersubgraph"):
        return ("ScriptedImporter:\n  internalIDToNameTable: []\n  externalObjects: {}\n  serializedVersion: 2\n"
                "  userData: \n  assetBundleName: \n  assetBundleVariant: \n"
                "  script: {fileID: 11500000, guid: 625f186215c104763be7675aa2d941aa, type: 3}\n")
    return "DefaultImporter:\n" + TRAILER

def skip(name):
    return name.startswith(".") or name.endswith("~")

def main():
    pkg = sys.argv[1] if len(sys.argv) > 1 else "Packages/com.polimi.shaderevo"
    written = 0
    for root, dirs, files in os.walk(pkg):
        dirs[:] = sorted(d for d in dirs if not skip(d))
        entries = [os.path.join(root, d) for d in dirs]
        entries += [os.path.join(root, f) for f in sorted(files) if not f.endswith(".meta") and not skip(f)]
        for entry in entries:
            meta = entry + ".meta"
            if os.path.exists(meta):
                continue
            with open(meta, "w", encoding="utf-8", newline="\n") as out:
                out.write("fileFormatVersion: 2\nguid: %s\n%s" % (uuid.uuid4().hex, body(entry)))
            written += 1
            print("wrote", meta)
    print("metas: %d written" % written)

if __name__ == "__main__":
    main()
